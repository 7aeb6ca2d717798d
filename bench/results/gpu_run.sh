#!/bin/bash
# GPU run of issue 16 (branch issue16 of fxrt): environment check, gl tests and goldens
# through EGL, the showcase's method table on GL timer queries. Outputs under $OUT.
set -u
G=/tmp/gpu; mkdir -p $G
if command -v xz >/dev/null; then xz -dc .gpu/bundle.tar.xz | tar -x -C $G
else python3 -c "import lzma,tarfile; tarfile.open(fileobj=lzma.open('.gpu/bundle.tar.xz')).extractall('$G')"; fi
for f in .gl/*.deb; do dpkg -x $f /; done; ldconfig
V=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json; [ -f $V ] && export __EGL_VENDOR_LIBRARY_FILENAMES=$V
mkdir -p /work && ln -sfn $G/wt16 /work/wt16
B=/work/wt16/build
GV=$(ldd --version 2>/dev/null | head -1 | grep -o '[0-9]\+\.[0-9]\+$'); echo "system glibc $GV"
RUN=""
export LD_LIBRARY_PATH=$G/lib
if [ -z "$GV" ] || [ "$(printf '%s\n' 2.36 "$GV" | sort -V | head -1)" != 2.36 ]; then
  RUN="$G/glibc/ld-linux-x86-64.so.2 --library-path $G/lib:$G/glibc:/usr/lib/x86_64-linux-gnu:/usr/local/nvidia/lib64:/usr/local/nvidia/lib"
  echo "using the carried glibc 2.36"
fi
{ date -u; uname -r; nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv; ls /usr/local/nvidia/share/glvnd/egl_vendor.d/ 2>&1
  $RUN $B/bench/paraboloid_bench --bad-flag 2>&1 | head -2; } 2>&1 | tee $OUT/env.txt
export FXRT_TEST_CONTEXT=egl
( cd $B && for t in tests/gl/fxrt_gl_tests tests/gl/fxrt_gl_fx_tests tests/showcase/fxrt_showcase_gl_tests; do
    echo "== $t"; timeout 80 $RUN ./$t 2>&1 | grep -E "^\[  (PASSED|FAILED|SKIPPED) |^\[==========\]|Failure|rror|Expected|Which is|evaluates to|^\[  FAILED|^\[  SKIPPED|^\[       OK" | head -120
  done ) > $OUT/gl_tests.txt 2>&1; grep -E "==|PASSED|FAILED  \]|SKIPPED \]" $OUT/gl_tests.txt
( cd /work/wt16 && for m in golden golden-features; do
    echo "== fxrt test tests/cli/$m/manifest.json --context egl"
    timeout 60 $RUN $B/bin/fxrt test tests/cli/$m/manifest.json --context egl --root /work/wt16 --out /tmp/out-$m --json $OUT/$m.json 2>&1 | tail -30
  done ) > $OUT/goldens.txt 2>&1; grep -E "==|passed|FAIL" $OUT/goldens.txt
( timeout 170 $RUN $B/bench/paraboloid_bench --gpu-timed --context egl --sizes 512,1024,2048 --frames ${FRAMES:-7}
  timeout 150 $RUN $B/bench/paraboloid_bench --gpu-timed --context egl --sizes 512,1024,2048 --objects 2000 --frames ${FRAMES:-7} ) > $OUT/gpu_timed.txt 2>&1
grep -E "^==|^  (paraboloid|cube|sphere|method)" $OUT/gpu_timed.txt
timeout 120 $RUN $B/bench/paraboloid_bench --quality --quick --context egl > $OUT/quality.txt 2>&1
grep -A3 "16x8\|mixed\|== seam" $OUT/quality.txt | grep -E "selective|GS-sub|plain|rim|seam|guard band \+ hemi" | head -20
