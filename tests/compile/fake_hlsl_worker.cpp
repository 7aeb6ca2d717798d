// A stand-in for fxrt-hlsl-worker that speaks its protocol and does what the request's entry
// point says: Succeed (a result larger than a socket buffer), Crash, Hang, Garbage (a reply
// that is not a result), Vanish (exit without a reply).
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

#include "fxrt/compile/isolated_frontend.h"

int main(int argc, char** argv) {
    using namespace fxrt;
    using namespace fxrt::detail;
    const int fd = workerSocketFromArguments(argc, argv);
    restoreDefaultFaultSignals();
    std::string bytes;
    while (fd >= 0 && readFrame(fd, bytes)) {
        DecodedWorkerRequest d;
        if (!decodeWorkerRequest(bytes, d)) return 3;
        const std::string& act = d.request.entryPoint;
        if (act == "Crash") std::raise(SIGSEGV);
        if (act == "Hang")
            for (;;) ::pause();
        if (act == "Vanish") return 0;
        if (act == "Garbage") {
            writeFrame(fd, "not a result");
            continue;
        }
        FrontendResult r;
        r.ok = true;
        for (uint32_t i = 0; i < 100'000; ++i) r.spirv.push_back(i * 2654435761u);
        r.diagnostics.warning({"user.fx", 12, 7}, "stage " + std::to_string(int(d.request.stage)) + " of '" + act + "'");
        r.diagnostics.note(d.fallback, std::string(d.request.source) + "|" + std::string(d.request.wholeUnit) + "|" +
                                           d.request.preamble + (d.request.dx9Compatible ? "|dx9" : "|d3d10"));
        r.diagnostics.error({"", 0, 0}, std::string("bytes \0 and \xff survive", 20));
        writeFrame(fd, serialiseFrontendResult(r));
    }
    return 0;
}
