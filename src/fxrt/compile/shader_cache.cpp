#include "fxrt/compile/shader_cache.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <list>
#include <mutex>
#include <sstream>
#include <thread>
#include <unordered_map>

#include <unistd.h>

namespace fxrt {

struct ShaderMemoryCache::Impl {
    struct Entry {
        detail::ShaderArtifact artifact;
        std::list<std::string>::iterator place;  // in `order`
    };
    mutable std::mutex mutex;
    size_t maxEntries = 128;
    std::unordered_map<std::string, Entry> entries;
    std::list<std::string> order;  // most recently used first
};

}  // namespace fxrt

namespace fxrt::detail {
namespace {

constexpr std::string_view kMagic = "fxrt-shader-cache 2\n";

uint64_t mix(uint64_t h) {
    h ^= h >> 33; h *= 0xff51afd7ed558ccdull; h ^= h >> 33; h *= 0xc4ceb9fe1a85ec53ull; h ^= h >> 33;
    return h;
}

class Writer {
public:
    void u32(uint32_t v) { m_out.append(reinterpret_cast<const char*>(&v), 4); }
    void f32(float v) { uint32_t u; std::memcpy(&u, &v, 4); u32(u); }
    void str(std::string_view s) { u32(static_cast<uint32_t>(s.size())); m_out.append(s); }
    void type(const ValueType& t) {
        u32(static_cast<uint32_t>(t.base)); u32(t.rows); u32(t.columns); u32(t.arraySize); u32(static_cast<uint32_t>(t.textureKind));
    }
    void loc(const SourceLocation& l) { str(l.file); u32(l.line); u32(l.column); }
    std::string take() { return std::move(m_out); }

private:
    std::string m_out;
};

class Reader {
public:
    explicit Reader(std::string_view in) : m_in(in) {}
    bool ok() const { return m_ok; }
    bool atEnd() const { return m_pos == m_in.size(); }
    uint32_t u32() {
        if (m_pos + 4 > m_in.size()) { m_ok = false; return 0; }
        uint32_t v;
        std::memcpy(&v, m_in.data() + m_pos, 4);
        m_pos += 4;
        return v;
    }
    std::string str() {
        uint32_t n = u32();
        if (!m_ok || n > m_in.size() - m_pos) { m_ok = false; return {}; }
        std::string s(m_in.substr(m_pos, n));
        m_pos += n;
        return s;
    }
    // A count that must fit in what is left (each element takes at least `minBytes`).
    uint32_t count(uint32_t minBytes) {
        uint32_t n = u32();
        if (!m_ok || uint64_t(n) * minBytes > m_in.size() - m_pos) { m_ok = false; return 0; }
        return n;
    }
    ValueType type() {
        ValueType t;
        uint32_t base = u32();
        t.rows = static_cast<uint8_t>(u32());
        t.columns = static_cast<uint8_t>(u32());
        t.arraySize = u32();
        uint32_t kind = u32();
        if (base > static_cast<uint32_t>(BaseType::Struct) || kind > static_cast<uint32_t>(TextureKind::Texture2DArray)) m_ok = false;
        t.base = static_cast<BaseType>(base);
        t.textureKind = static_cast<TextureKind>(kind);
        return t;
    }
    SourceLocation loc() {
        SourceLocation l;
        l.file = str(); l.line = u32(); l.column = u32();
        return l;
    }

private:
    std::string_view m_in;
    size_t m_pos = 0;
    bool m_ok = true;
};

void writeInterface(Writer& w, const std::vector<InterfaceVariable>& v) {
    w.u32(static_cast<uint32_t>(v.size()));
    for (const auto& x : v) { w.str(x.semantic); w.str(x.name); w.type(x.type); w.u32(x.location); w.u32(x.locationCount); w.u32(x.patch); }
}

bool readInterface(Reader& r, std::vector<InterfaceVariable>& v) {
    uint32_t n = r.count(36);
    for (uint32_t i = 0; i < n && r.ok(); ++i) {
        InterfaceVariable x;
        x.semantic = r.str(); x.name = r.str(); x.type = r.type(); x.location = r.u32(); x.locationCount = r.u32(); x.patch = r.u32() != 0;
        v.push_back(std::move(x));
    }
    return r.ok();
}

void writeStrings(Writer& w, const std::vector<std::string>& v) {
    w.u32(static_cast<uint32_t>(v.size()));
    for (const auto& s : v) w.str(s);
}

void readStrings(Reader& r, std::vector<std::string>& v) {
    uint32_t n = r.count(4);
    for (uint32_t i = 0; i < n && r.ok(); ++i) v.push_back(r.str());
}

}  // namespace

ContentHash& ContentHash::add(std::string_view bytes) {
    for (unsigned char c : bytes) {
        m_a = (m_a ^ c) * 0x100000001b3ull;
        m_b = (m_b ^ (c + 0x9e)) * 0x00000100000001b3ull + 0x9e3779b97f4a7c15ull;
    }
    // Length framing so ("ab","c") and ("a","bc") differ.
    m_a = mix(m_a ^ bytes.size());
    m_b = mix(m_b + bytes.size() * 0x9e3779b97f4a7c15ull);
    return *this;
}

std::string ContentHash::hex() const {
    char buf[33];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(m_a), static_cast<unsigned long long>(m_b));
    return buf;
}

std::string serialiseArtifact(const ShaderArtifact& a) {
    Writer w;
    w.u32(static_cast<uint32_t>(a.shader.stage));
    w.str(a.shader.entryPoint);
    w.str(a.shader.profile);
    w.str(a.shader.glslangEntryPoint);
    w.u32(static_cast<uint32_t>(a.shader.spirv.size()));
    for (uint32_t word : a.shader.spirv) w.u32(word);
    w.str(a.shader.glsl);
    writeInterface(w, a.inputs);
    writeInterface(w, a.outputs);
    w.u32(static_cast<uint32_t>(a.blocks.size()));
    for (const auto& b : a.blocks) {
        w.str(b.name); w.str(b.glslName); w.u32(b.binding); w.u32(b.size);
        w.u32(static_cast<uint32_t>(b.members.size()));
        for (const auto& m : b.members) {
            w.str(m.name); w.u32(m.parameter); w.type(m.type); w.u32(m.offset); w.u32(m.size);
            w.u32(m.arrayStride); w.u32(m.matrixStride); w.u32(m.rowMajor);
        }
    }
    w.u32(static_cast<uint32_t>(a.samplers.size()));
    for (const auto& s : a.samplers) {
        w.u32(s.sampler); w.u32(s.texture); w.u32(s.textureUnit); w.u32(static_cast<uint32_t>(s.kind)); w.str(s.glslName);
    }
    writeStrings(w, a.samplerNames);
    writeStrings(w, a.textureNames);
    writeStrings(w, a.usedMembers);
    writeStrings(w, a.missingInputs);
    w.u32(static_cast<uint32_t>(a.diagnostics.size()));
    for (const auto& d : a.diagnostics) { w.u32(static_cast<uint32_t>(d.severity)); w.loc(d.location); w.str(d.message); }
    std::string payload = w.take();
    std::string out(kMagic);
    out += ContentHash().add(payload).hex();
    out += payload;
    return out;
}

std::optional<ShaderArtifact> deserialiseArtifact(std::string_view bytes) {
    if (bytes.size() < kMagic.size() + 32 || bytes.substr(0, kMagic.size()) != kMagic) return std::nullopt;
    std::string_view sum = bytes.substr(kMagic.size(), 32);
    std::string_view payload = bytes.substr(kMagic.size() + 32);
    if (ContentHash().add(payload).hex() != sum) return std::nullopt;
    Reader r(payload);
    ShaderArtifact a;
    uint32_t stage = r.u32();
    if (stage >= kShaderStageCount) return std::nullopt;
    a.shader.stage = static_cast<ShaderStage>(stage);
    a.shader.entryPoint = r.str();
    a.shader.profile = r.str();
    a.shader.glslangEntryPoint = r.str();
    uint32_t words = r.count(4);
    a.shader.spirv.reserve(words);
    for (uint32_t i = 0; i < words && r.ok(); ++i) a.shader.spirv.push_back(r.u32());
    a.shader.glsl = r.str();
    readInterface(r, a.inputs);
    readInterface(r, a.outputs);
    uint32_t blocks = r.count(16);
    for (uint32_t i = 0; i < blocks && r.ok(); ++i) {
        ParameterBlockLayout b;
        b.name = r.str(); b.glslName = r.str(); b.binding = r.u32(); b.size = r.u32();
        uint32_t members = r.count(48);
        for (uint32_t k = 0; k < members && r.ok(); ++k) {
            BlockMember m;
            m.name = r.str(); m.parameter = r.u32(); m.type = r.type(); m.offset = r.u32(); m.size = r.u32();
            m.arrayStride = r.u32(); m.matrixStride = r.u32(); m.rowMajor = r.u32() != 0;
            b.members.push_back(std::move(m));
        }
        a.blocks.push_back(std::move(b));
    }
    uint32_t samplers = r.count(20);
    for (uint32_t i = 0; i < samplers && r.ok(); ++i) {
        SamplerBinding s;
        s.sampler = r.u32(); s.texture = r.u32(); s.textureUnit = r.u32();
        uint32_t kind = r.u32();
        if (kind > static_cast<uint32_t>(TextureKind::Texture2DArray)) return std::nullopt;
        s.kind = static_cast<TextureKind>(kind);
        s.glslName = r.str();
        a.samplers.push_back(std::move(s));
    }
    readStrings(r, a.samplerNames);
    readStrings(r, a.textureNames);
    readStrings(r, a.usedMembers);
    readStrings(r, a.missingInputs);
    uint32_t diags = r.count(16);
    for (uint32_t i = 0; i < diags && r.ok(); ++i) {
        Diagnostic d;
        uint32_t sev = r.u32();
        if (sev > static_cast<uint32_t>(Severity::Note)) return std::nullopt;
        d.severity = static_cast<Severity>(sev);
        d.location = r.loc();
        d.message = r.str();
        a.diagnostics.push_back(std::move(d));
    }
    if (!r.ok() || !r.atEnd()) return std::nullopt;
    if (a.samplerNames.size() != a.samplers.size() || a.textureNames.size() != a.samplers.size()) return std::nullopt;
    if (a.shader.spirv.size() < 5 || a.shader.spirv[0] != 0x07230203u) return std::nullopt;
    return a;
}

std::string ShaderCache::path(const std::string& key) const { return m_dir + "/" + key + ".fxsc"; }

std::optional<ShaderArtifact> ShaderCache::load(const std::string& key) const {
    std::ifstream in(path(key), std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return deserialiseArtifact(ss.str());
}

void ShaderCache::store(const std::string& key, const ShaderArtifact& artifact) const {
    std::error_code ec;
    std::filesystem::create_directories(m_dir, ec);
    static std::atomic<uint64_t> counter{0};
    // Unique temp name per writer (process, thread, call) so concurrent compiles never share one.
    std::string tmp = path(key) + ".tmp" + std::to_string(::getpid()) + "_" +
                      std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id())) + "_" + std::to_string(counter++);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return;
        std::string bytes = serialiseArtifact(artifact);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out) { out.close(); std::filesystem::remove(tmp, ec); return; }
    }
    std::filesystem::rename(tmp, path(key), ec);
    if (ec) std::filesystem::remove(tmp, ec);
}

std::optional<ShaderArtifact> memoryCacheLoad(ShaderMemoryCache& cache, const std::string& key) {
    ShaderMemoryCache::Impl& impl = cache.impl();
    std::lock_guard lock(impl.mutex);
    auto it = impl.entries.find(key);
    if (it == impl.entries.end()) return std::nullopt;
    impl.order.splice(impl.order.begin(), impl.order, it->second.place);  // most recently used
    return it->second.artifact;
}

void memoryCacheStore(ShaderMemoryCache& cache, const std::string& key, const ShaderArtifact& artifact) {
    ShaderMemoryCache::Impl& impl = cache.impl();
    std::lock_guard lock(impl.mutex);
    if (auto it = impl.entries.find(key); it != impl.entries.end()) {
        it->second.artifact = artifact;
        impl.order.splice(impl.order.begin(), impl.order, it->second.place);
        return;
    }
    impl.order.push_front(key);
    impl.entries.emplace(key, ShaderMemoryCache::Impl::Entry{artifact, impl.order.begin()});
    while (impl.entries.size() > impl.maxEntries && !impl.order.empty()) {
        impl.entries.erase(impl.order.back());
        impl.order.pop_back();
    }
}

}  // namespace fxrt::detail

namespace fxrt {

ShaderMemoryCache::ShaderMemoryCache(size_t maxEntries) : m_impl(std::make_unique<Impl>()) {
    m_impl->maxEntries = std::max<size_t>(1, maxEntries);
}

ShaderMemoryCache::~ShaderMemoryCache() = default;

size_t ShaderMemoryCache::size() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->entries.size();
}

}  // namespace fxrt
