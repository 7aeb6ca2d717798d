#!/bin/bash
# GPU run of issue 16b (branch issue16b, /work/wt16): the chunked selective generation on
# NVIDIA: showcase gl tests through EGL, the method table on GL timer queries.
set -u
G=/tmp/gpu; mkdir -p $G
xz -dc .gpu/bundle.tar.xz | tar -x -C $G          # lib/ and glibc/ (and an older wt16 tree)
rm -rf $G/wt16/build $G/wt16/effects
xz -dc .gpu16/bundle.tar.xz | tar -x -C $G        # this branch's effects and binaries
for f in .gl/*.deb; do dpkg -x $f /; done; ldconfig
V=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json; [ -f $V ] && export __EGL_VENDOR_LIBRARY_FILENAMES=$V
mkdir -p /work && ln -sfn $G/wt16 /work/wt16
B=/work/wt16/build; export LD_LIBRARY_PATH=$G/lib
{ date -u; nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv; } 2>&1 | tee $OUT/env.txt
( cd $B && FXRT_TEST_CONTEXT=egl timeout 90 ./tests/showcase/fxrt_showcase_gl_tests 2>&1 | grep -E "^\[  (PASSED|FAILED|SKIPPED) |^\[==========\]|Failure|rror|Expected|actual|trace|^\[       OK" | head -80 ) > $OUT/showcase_gl_tests.txt 2>&1
grep -E "PASSED|FAILED" $OUT/showcase_gl_tests.txt
( timeout 200 $B/bench/paraboloid_bench --gpu-timed --context egl --sizes 512,1024,2048 --frames 7
  timeout 120 $B/bench/paraboloid_bench --gpu-timed --context egl --sizes 512 --objects 2000 --frames 7 ) > $OUT/gpu_timed.txt 2>&1
grep -E "^==|^  (paraboloid|cube|sphere|method)" $OUT/gpu_timed.txt
