# Example GitHub Actions workflow: fxrt's golden-image tests, headless (OSMesa, llvmpipe), in a
# Debian 12 container, split over two jobs with --shard. Copy it to .github/workflows/ in your
# project and point the manifest at yours. README.md ("fxrt in CI") includes this file, and
# the test CiWorkflow.ExampleWorkflowRunsLocally runs its steps (all but the apt-get and
# cmake ones) against a built tree, so what is shown here is what was run.
name: effect tests
on: [push, pull_request]

jobs:
  effects:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2]
    steps:
      - name: Install packages
        run: |
          apt-get update
          DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
            ca-certificates git build-essential cmake ninja-build pkg-config \
            glslang-dev glslang-tools spirv-tools spirv-cross libspirv-cross-c-shared-dev \
            libosmesa6-dev libegl-dev libegl1-mesa-dev libgl-dev libgles-dev \
            libglfw3-dev libglm-dev nlohmann-json3-dev libstb-dev libfmt-dev libboost-wave-dev
      - uses: actions/checkout@v4
      - name: Build the fxrt command line tool
        run: |
          cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
            -DFXRT_BUILD_TESTS=OFF -DFXRT_BUILD_BENCHMARKS=OFF -DFXRT_BUILD_BROWSER=OFF
          cmake --build build --target fxrt_cli
      - name: Golden-image tests (shard ${{ matrix.shard }} of 2)
        run: |
          build/bin/fxrt test tests/cli/golden/manifest.json --shard ${{ matrix.shard }}/2 \
            --out out/effects-${{ matrix.shard }} --junit out/effects-${{ matrix.shard }}/junit.xml \
            --json out/effects-${{ matrix.shard }}/results.json --diagnostics-format github
      - name: Upload images, report.html and the reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: effect-tests-${{ matrix.shard }}
          path: out/effects-${{ matrix.shard }}
