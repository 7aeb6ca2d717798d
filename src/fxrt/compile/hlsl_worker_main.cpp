// fxrt-hlsl-worker: glslang in its own process, for IsolatedFrontend (isolated_frontend.h).
//
//   fxrt-hlsl-worker --socket-fd=N
//
// Reads compile requests from the socket, answers each with a FrontendResult, and exits when
// the socket closes. Not meant to be run by hand. Its address space is capped (2 GiB beyond
// what it starts with) so a glslang blow-up on a hostile effect ends as an error, not as the
// machine swapping.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "fxrt/compile/isolated_frontend.h"
#include "fxrt/compile/source_lines.h"

#if defined(__SANITIZE_ADDRESS__)
#define FXRT_WORKER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FXRT_WORKER_ASAN 1
#endif
#endif

namespace {

constexpr size_t kExtraAddressSpace = size_t(2) << 30;

void capAddressSpace() {
#ifndef FXRT_WORKER_ASAN  // AddressSanitizer's shadow memory needs terabytes of address space
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (!f) return;
    const bool got = std::fscanf(f, "%lu", &pages) == 1;
    std::fclose(f);
    if (!got) return;
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + kExtraAddressSpace;
    setrlimit(RLIMIT_AS, &limit);
#endif
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fxrt;
    using namespace fxrt::detail;
    const int fd = workerSocketFromArguments(argc, argv);
    restoreDefaultFaultSignals();
    if (fd < 0) {
        std::fprintf(stderr, "fxrt-hlsl-worker: started by fxrt to run glslang; not for use by hand\n");
        return 2;
    }
    signal(SIGPIPE, SIG_IGN);
    capAddressSpace();
    std::string bytes;
    while (readFrame(fd, bytes)) {
        DecodedWorkerRequest decoded;
        if (!decodeWorkerRequest(bytes, decoded)) return 3;
        FrontendResult result;
        bool poisoned = false;  // after an exception glslang's pools are not to be trusted
        try {
            const SourceLines lines(decoded.wholeUnit);
            result = glslangFrontend().compile(decoded.request, lines, decoded.fallback);
        } catch (const std::bad_alloc&) {
            result = FrontendResult{};
            result.diagnostics.error(decoded.fallback, "glslang ran out of memory compiling '" + decoded.request.entryPoint +
                                                           "' (fxrt gives the HLSL compiler " +
                                                           std::to_string(kExtraAddressSpace >> 20) + " MiB)");
            poisoned = true;
        } catch (const std::exception& e) {
            result = FrontendResult{};
            result.diagnostics.error(decoded.fallback,
                                     "glslang failed compiling '" + decoded.request.entryPoint + "': " + e.what());
            poisoned = true;
        }
        if (!writeFrame(fd, serialiseFrontendResult(result)) || poisoned) return 0;
    }
    return 0;
}
