// fxrt compile (internal): an HlslFrontend that runs glslang in worker processes.
//
// glslang is fed untrusted effects, and it crashes on some of them (a null read in
// HlslParseContext::addGenMulArgumentConversion for mul() of a one-component vector and a
// matrix, found by fuzzing; runaway recursion on deep expressions). Inside a host that would
// end the browser with the user's session, or a whole `fxrt test` run. So glslang runs in
// fxrt-hlsl-worker, a small executable started with posix_spawn (not fork: a forked copy of a
// GL host shares its pages copy-on-write, and measured 35 ms and 13,900 page faults a shader
// in reload_bench, most of them paid by the host's next frame). A worker serves one request at
// a time over a socket and is kept for the next; one that dies, overruns the time limit or is
// cancelled becomes an error Diagnostic at the shader's position and is replaced by a fresh
// one on the next compile.
#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include <sys/types.h>

#include "fxrt/compile/hlsl_frontend.h"

namespace fxrt::detail {

struct IsolationLimits {
    // A real effect's shader compiles in well under a second on the 2-core CI machine.
    std::chrono::milliseconds time{60'000};
};

class IsolatedFrontend final : public HlslFrontend {
public:
    // `workerPath`: an executable speaking the protocol below (fxrt-hlsl-worker; the tests give
    // one that misbehaves on purpose).
    explicit IsolatedFrontend(std::string workerPath, IsolationLimits limits = {});
    ~IsolatedFrontend() override;
    IsolatedFrontend(const IsolatedFrontend&) = delete;
    IsolatedFrontend& operator=(const IsolatedFrontend&) = delete;

    FrontendResult compile(const FrontendRequest& request, const SourceLines& lines,
                           const SourceLocation& fallback) override;
    const std::string& workerPath() const { return m_workerPath; }
    // Workers started so far (a crash or a time-out costs one more).
    size_t workersStarted() const;

private:
    struct Worker {
        pid_t pid = -1;
        int socket = -1;
    };
    enum class Outcome { Done, WorkerLost, TimedOut, Cancelled };
    Worker spawn(std::string& error);
    Outcome exchange(Worker& worker, const std::string& request, const std::atomic<bool>* cancel, std::string& response);
    static int discard(Worker& worker);  // kills, reaps, closes; returns the wait status

    std::string m_workerPath;
    IsolationLimits m_limits;
    mutable std::mutex m_mutex;
    std::vector<Worker> m_idle;
    size_t m_started = 0;
};

// The protocol: each message is a little-endian u32 length and that many bytes.
std::string encodeWorkerRequest(const FrontendRequest& request, const SourceLocation& fallback);
struct DecodedWorkerRequest {
    FrontendRequest request;  // its string_views point into `storage`
    SourceLocation fallback;
    std::string source, wholeUnit;
};
bool decodeWorkerRequest(std::string_view bytes, DecodedWorkerRequest& out);
std::string serialiseFrontendResult(const FrontendResult& result);
bool deserialiseFrontendResult(std::string_view bytes, FrontendResult& out);
// Blocking framed I/O for the worker's side (MSG_NOSIGNAL: a gone peer is an error, not SIGPIPE).
bool readFrame(int fd, std::string& out);
bool writeFrame(int fd, std::string_view bytes);
// A worker's socket, from its `--socket-fd=N` argument; -1 when absent.
int workerSocketFromArguments(int argc, char** argv);
// A worker's faults end it with their signal, for the host to name: the handlers a sanitizer
// installed before main are put back to the default.
void restoreDefaultFaultSignals();

}  // namespace fxrt::detail
