#!/bin/bash
# Second GPU call: the two golden-features cases that differ (diff images back) and a
# repeat of the timed table (run-to-run spread on the same card).
set -u
G=/tmp/gpu; mkdir -p $G; xz -dc .gpu/bundle.tar.xz | tar -x -C $G
for f in .gl/*.deb; do dpkg -x $f /; done; ldconfig
V=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json; [ -f $V ] && export __EGL_VENDOR_LIBRARY_FILENAMES=$V
mkdir -p /work && ln -sfn $G/wt16 /work/wt16; B=/work/wt16/build; export LD_LIBRARY_PATH=$G/lib
cd /work/wt16 && timeout 60 $B/bin/fxrt test tests/cli/golden-features/manifest.json --context egl --root /work/wt16 --out /tmp/gf --case textured-sphere --case bloom-post-test-card 2>&1 | tail -5
for c in textured-sphere bloom-post-test-card; do cp /tmp/gf/$c.diff.png /tmp/gf/$c.actual.png $OUT/ 2>/dev/null; done
timeout 200 $B/bench/paraboloid_bench --gpu-timed --context egl --sizes 512,1024,2048 --frames 7 > $OUT/gpu_timed_repeat.txt 2>&1
grep -E "^==|selective|guard band|face cull \+|host face cull$|host face cull " $OUT/gpu_timed_repeat.txt
