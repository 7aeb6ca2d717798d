// fxrt compile (internal): content-addressed on-disk cache of compiled shaders.
//
// Key: a hash over everything the output depends on (the glslang unit, included files,
// defines, options, tool versions, the shader's identity). Value: the ShaderArtifact,
// serialised with a checksum. Writes go to a temp file renamed into place, so readers never
// see half a file; an entry that does not parse or fails its checksum is treated as a miss
// (and overwritten), never trusted.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fxrt/compile/compiler.h"
#include "fxrt/compile/shader_artifact.h"

namespace fxrt::detail {

// 128-bit content hash as 32 hex digits (two independent 64-bit FNV-1a/mix lanes).
class ContentHash {
public:
    ContentHash& add(std::string_view bytes);
    std::string hex() const;

private:
    uint64_t m_a = 0xcbf29ce484222325ull;
    uint64_t m_b = 0x84222325cbf29ce4ull;
};

class ShaderCache {
public:
    explicit ShaderCache(std::string dir) : m_dir(std::move(dir)) {}
    bool enabled() const { return !m_dir.empty(); }
    std::optional<ShaderArtifact> load(const std::string& key) const;
    // Best effort: a cache that cannot be written only costs speed.
    void store(const std::string& key, const ShaderArtifact& artifact) const;

private:
    std::string path(const std::string& key) const;
    std::string m_dir;
};

// The in-memory cache behind fxrt::ShaderMemoryCache (compiler.h).
std::optional<ShaderArtifact> memoryCacheLoad(ShaderMemoryCache& cache, const std::string& key);
void memoryCacheStore(ShaderMemoryCache& cache, const std::string& key, const ShaderArtifact& artifact);

// Exposed for tests: byte form of an artifact and back (nullopt when malformed).
std::string serialiseArtifact(const ShaderArtifact& artifact);
std::optional<ShaderArtifact> deserialiseArtifact(std::string_view bytes);

}  // namespace fxrt::detail
