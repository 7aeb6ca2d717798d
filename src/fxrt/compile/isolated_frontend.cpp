#include "fxrt/compile/isolated_frontend.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace fxrt::detail {

namespace {

constexpr char kResultMagic[8] = {'F', 'X', 'R', 'T', 'F', 'E', '0', '1'};
constexpr char kRequestMagic[8] = {'F', 'X', 'R', 'T', 'R', 'Q', '0', '1'};
constexpr uint32_t kMaxFrame = 1u << 30;

void putU32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
void putString(std::string& out, std::string_view s) {
    putU32(out, static_cast<uint32_t>(s.size()));
    out.append(s.data(), s.size());
}

class WireReader {
public:
    explicit WireReader(std::string_view bytes) : m_bytes(bytes) {}
    bool u32(uint32_t& v) {
        if (m_bytes.size() - m_pos < sizeof v) return false;
        std::memcpy(&v, m_bytes.data() + m_pos, sizeof v);
        m_pos += sizeof v;
        return true;
    }
    bool string(std::string& s) {
        uint32_t n = 0;
        if (!u32(n) || m_bytes.size() - m_pos < n) return false;
        s.assign(m_bytes.data() + m_pos, n);
        m_pos += n;
        return true;
    }
    bool words(std::vector<uint32_t>& w) {
        uint32_t n = 0;
        if (!u32(n) || (m_bytes.size() - m_pos) / sizeof(uint32_t) < n) return false;
        w.resize(n);
        if (n) std::memcpy(w.data(), m_bytes.data() + m_pos, size_t(n) * sizeof(uint32_t));
        m_pos += size_t(n) * sizeof(uint32_t);
        return true;
    }
    bool magic(const char (&m)[8]) {
        if (m_bytes.size() - m_pos < 8 || std::memcmp(m_bytes.data() + m_pos, m, 8) != 0) return false;
        m_pos += 8;
        return true;
    }
    bool atEnd() const { return m_pos == m_bytes.size(); }

private:
    std::string_view m_bytes;
    size_t m_pos = 0;
};

bool sendAll(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n;
        size -= size_t(n);
    }
    return true;
}

std::string frame(std::string_view bytes) {
    std::string out;
    putU32(out, static_cast<uint32_t>(bytes.size()));
    out.append(bytes.data(), bytes.size());
    return out;
}

FrontendResult failure(const SourceLocation& where, std::string message) {
    FrontendResult r;
    r.diagnostics.error(where, std::move(message));
    return r;
}

std::string describeStatus(int status) {
    if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        return "crashed (signal " + std::to_string(signal) + ", " + strsignal(signal) + ")";
    }
    if (WIFEXITED(status)) return "stopped without a result (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    return "stopped without a result";
}

}  // namespace

std::string encodeWorkerRequest(const FrontendRequest& request, const SourceLocation& fallback) {
    std::string out(kRequestMagic, sizeof kRequestMagic);
    putU32(out, static_cast<uint32_t>(request.stage));
    putU32(out, request.dx9Compatible ? 1 : 0);
    putString(out, request.entryPoint);
    putString(out, request.preamble);
    putString(out, request.source);
    putString(out, request.wholeUnit);
    putString(out, fallback.file);
    putU32(out, fallback.line);
    putU32(out, fallback.column);
    return out;
}

bool decodeWorkerRequest(std::string_view bytes, DecodedWorkerRequest& out) {
    WireReader r(bytes);
    uint32_t stage = 0, dx9 = 0;
    if (!r.magic(kRequestMagic) || !r.u32(stage) || stage > uint32_t(ShaderStage::Compute) || !r.u32(dx9) || dx9 > 1 ||
        !r.string(out.request.entryPoint) || !r.string(out.request.preamble) || !r.string(out.source) ||
        !r.string(out.wholeUnit) || !r.string(out.fallback.file) || !r.u32(out.fallback.line) ||
        !r.u32(out.fallback.column) || !r.atEnd())
        return false;
    out.request.stage = static_cast<ShaderStage>(stage);
    out.request.dx9Compatible = dx9 == 1;
    out.request.source = out.source;
    out.request.wholeUnit = out.wholeUnit;
    return true;
}

std::string serialiseFrontendResult(const FrontendResult& result) {
    std::string out(kResultMagic, sizeof kResultMagic);
    putU32(out, result.ok ? 1 : 0);
    putU32(out, static_cast<uint32_t>(result.spirv.size()));
    out.append(reinterpret_cast<const char*>(result.spirv.data()), result.spirv.size() * sizeof(uint32_t));
    putU32(out, static_cast<uint32_t>(result.diagnostics.items().size()));
    for (const Diagnostic& d : result.diagnostics.items()) {
        putU32(out, static_cast<uint32_t>(d.severity));
        putString(out, d.location.file);
        putU32(out, d.location.line);
        putU32(out, d.location.column);
        putString(out, d.message);
    }
    return out;
}

bool deserialiseFrontendResult(std::string_view bytes, FrontendResult& out) {
    WireReader r(bytes);
    FrontendResult result;
    uint32_t ok = 0, count = 0;
    if (!r.magic(kResultMagic) || !r.u32(ok) || ok > 1 || !r.words(result.spirv) || !r.u32(count)) return false;
    result.ok = ok == 1;
    for (uint32_t i = 0; i < count; ++i) {
        Diagnostic d;
        uint32_t severity = 0;
        if (!r.u32(severity) || severity > uint32_t(Severity::Note) || !r.string(d.location.file) ||
            !r.u32(d.location.line) || !r.u32(d.location.column) || !r.string(d.message))
            return false;
        d.severity = static_cast<Severity>(severity);
        result.diagnostics.add(std::move(d));
    }
    if (!r.atEnd()) return false;
    out = std::move(result);
    return true;
}

bool readFrame(int fd, std::string& out) {
    auto readExactly = [fd](char* data, size_t size) {
        while (size > 0) {
            const ssize_t n = ::read(fd, data, size);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            data += n;
            size -= size_t(n);
        }
        return true;
    };
    uint32_t size = 0;
    if (!readExactly(reinterpret_cast<char*>(&size), sizeof size) || size > kMaxFrame) return false;
    out.resize(size);
    return readExactly(out.data(), size);
}

bool writeFrame(int fd, std::string_view bytes) {
    const std::string f = frame(bytes);
    return sendAll(fd, f.data(), f.size());
}

void restoreDefaultFaultSignals() {
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) signal(s, SIG_DFL);
}

int workerSocketFromArguments(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--socket-fd=", 12) == 0) return std::atoi(argv[i] + 12);
    return -1;
}

IsolatedFrontend::IsolatedFrontend(std::string workerPath, IsolationLimits limits)
    : m_workerPath(std::move(workerPath)), m_limits(limits) {}

IsolatedFrontend::~IsolatedFrontend() {
    for (Worker& w : m_idle) discard(w);
}

size_t IsolatedFrontend::workersStarted() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_started;
}

IsolatedFrontend::Worker IsolatedFrontend::spawn(std::string& error) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
        error = std::string("socketpair: ") + std::strerror(errno);
        return {};
    }
    // The worker talks on fd 3 (dup2 clears close-on-exec there; every other fd of the host
    // is close-on-exec or not the worker's business).
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pair[1], 3);
    char* argv[] = {const_cast<char*>(m_workerPath.c_str()), const_cast<char*>("--socket-fd=3"), nullptr};
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, m_workerPath.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pair[1]);
    if (rc != 0) {
        ::close(pair[0]);
        error = m_workerPath + ": " + std::strerror(rc);
        return {};
    }
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_started;
    }
    return {pid, pair[0]};
}

int IsolatedFrontend::discard(Worker& worker) {
    int status = 0;
    if (worker.socket >= 0) ::close(worker.socket);
    if (worker.pid > 0) {
        // A worker whose socket closed exits by itself; one that hangs does not.
        pid_t done = 0;
        for (int i = 0; i < 20 && (done = waitpid(worker.pid, &status, WNOHANG)) == 0; ++i) ::usleep(500);
        if (done == 0) {
            kill(worker.pid, SIGKILL);
            while (waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
            }
        }
    }
    worker = {};
    return status;
}

IsolatedFrontend::Outcome IsolatedFrontend::exchange(Worker& worker, const std::string& request,
                                                     const std::atomic<bool>* cancel, std::string& response) {
    const std::string framed = frame(request);
    if (!sendAll(worker.socket, framed.data(), framed.size())) return Outcome::WorkerLost;
    // The reply: a u32 length, then that many bytes; read as it comes, watching the clock and
    // the cancel flag.
    std::string bytes;
    size_t wanted = sizeof(uint32_t);
    bool haveLength = false;
    const auto deadline = std::chrono::steady_clock::now() + m_limits.time;
    char buffer[1 << 16];
    for (;;) {
        if (haveLength && bytes.size() == wanted) break;
        if (cancel && cancel->load(std::memory_order_relaxed)) return Outcome::Cancelled;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return Outcome::TimedOut;
        pollfd p{worker.socket, POLLIN, 0};
        // Wake at least every 50 ms to see a cancel request.
        const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 50)));
        if (ready < 0 && errno != EINTR) return Outcome::WorkerLost;
        if (ready <= 0) continue;
        const ssize_t n = ::read(worker.socket, buffer, std::min(sizeof buffer, wanted - bytes.size()));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Outcome::WorkerLost;
        bytes.append(buffer, size_t(n));
        if (!haveLength && bytes.size() == sizeof(uint32_t)) {
            uint32_t size = 0;
            std::memcpy(&size, bytes.data(), sizeof size);
            if (size > kMaxFrame) return Outcome::WorkerLost;
            haveLength = true;
            bytes.clear();
            wanted = size;
        }
    }
    response = std::move(bytes);
    return Outcome::Done;
}

FrontendResult IsolatedFrontend::compile(const FrontendRequest& request, const SourceLines&, const SourceLocation& fallback) {
    const std::string what = "'" + request.entryPoint + "'";
    const std::string message = encodeWorkerRequest(request, fallback);
    // A kept worker may have gone since its last reply (killed from outside): one fresh try.
    for (int attempt = 0; attempt < 2; ++attempt) {
        Worker worker;
        bool reused = false;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            if (!m_idle.empty()) {
                worker = m_idle.back();
                m_idle.pop_back();
                reused = true;
            }
        }
        if (!reused) {
            std::string error;
            worker = spawn(error);
            if (worker.pid < 0) return failure(fallback, "cannot start the HLSL compiler process for " + what + ": " + error);
        }
        std::string response;
        const Outcome outcome = exchange(worker, message, request.cancel, response);
        if (outcome == Outcome::Done) {
            FrontendResult result;
            if (deserialiseFrontendResult(response, result)) {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_idle.push_back(worker);
                return result;
            }
            discard(worker);
            return failure(fallback, "the HLSL compiler process sent a malformed reply for " + what);
        }
        const int status = discard(worker);
        if (outcome == Outcome::Cancelled) return failure(fallback, "compile cancelled");
        if (outcome == Outcome::TimedOut) {
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%.1f", double(m_limits.time.count()) / 1000.0);
            return failure(fallback, "glslang did not finish compiling " + what + " within " + seconds + " s and was stopped");
        }
        if (reused && attempt == 0) continue;
        return failure(fallback, "glslang " + describeStatus(status) + " compiling " + what +
                                     "; it runs in a separate process (fxrt-hlsl-worker), so nothing else is "
                                     "affected. This is a glslang bug on this input: simplify the expression it "
                                     "stopped on, or report it with the file");
    }
    return failure(fallback, "the HLSL compiler process could not be used for " + what);
}

namespace {

bool executable(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// The worker: $FXRT_HLSL_WORKER; the one beside the running executable (bin/../libexec/fxrt/,
// which is also the build tree's layout, so an installed or relocated fxrt uses its own);
// the build tree's; the configured install path.
std::string findWorker() {
    if (const char* env = std::getenv("FXRT_HLSL_WORKER"); env && *env) return env;
    std::vector<std::filesystem::path> candidates;
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back(self.parent_path().parent_path() / "libexec" / "fxrt" / "fxrt-hlsl-worker");
#ifdef FXRT_HLSL_WORKER_BUILD_PATH
    candidates.emplace_back(FXRT_HLSL_WORKER_BUILD_PATH);
#endif
#ifdef FXRT_HLSL_WORKER_INSTALL_PATH
    candidates.emplace_back(FXRT_HLSL_WORKER_INSTALL_PATH);
#endif
    for (const auto& c : candidates)
        if (executable(c)) return c.string();
    return "";
}

bool inProcessRequested() {
    const char* v = std::getenv("FXRT_GLSLANG_IN_PROCESS");
    return v && *v && std::strcmp(v, "0") != 0;
}

IsolatedFrontend* isolated() {
    static IsolatedFrontend* frontend = []() -> IsolatedFrontend* {
        if (inProcessRequested()) return nullptr;
        const std::string worker = findWorker();
        // Kept for the process's life: workers exit when their socket closes with it.
        return worker.empty() ? nullptr : new IsolatedFrontend(worker);
    }();
    return frontend;
}

}  // namespace

HlslFrontend& defaultHlslFrontend() {
    if (IsolatedFrontend* f = isolated()) return *f;
    return glslangFrontend();
}

std::string hlslCompilerProcessDescription() {
    if (IsolatedFrontend* f = isolated()) return "glslang runs in worker processes (" + f->workerPath() + ")";
    if (inProcessRequested()) return "glslang runs in this process (FXRT_GLSLANG_IN_PROCESS is set)";
    return "glslang runs in this process (fxrt-hlsl-worker not found: a glslang crash ends the process)";
}

}  // namespace fxrt::detail
