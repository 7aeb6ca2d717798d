#include "fxrt/reload/recording_file_system.h"

namespace fxrt {

uint64_t hashContent(std::string_view bytes) {
    uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

void RecordingFileSystem::record(const std::string& path, const std::optional<std::string>& contents,
                                 bool probedOnly, bool found) {
    std::lock_guard lock(m_mutex);
    auto [it, inserted] = m_index.try_emplace(path, m_order.size());
    if (inserted) m_order.push_back({path, std::nullopt, false});
    FileDependency& dep = m_order[it->second];
    if (probedOnly) {
        // exists() tells nothing about contents; keep a hash an earlier read recorded.
        dep.existed = dep.existed || found;
        return;
    }
    dep.existed = contents.has_value();
    dep.contentHash = contents ? std::optional<uint64_t>(hashContent(*contents)) : std::nullopt;
}

std::optional<std::string> RecordingFileSystem::readFile(const std::string& path) {
    std::optional<std::string> contents = m_inner.readFile(path);
    record(path, contents, false, contents.has_value());
    return contents;
}

bool RecordingFileSystem::exists(const std::string& path) {
    bool found = m_inner.exists(path);
    record(path, std::nullopt, true, found);
    return found;
}

std::vector<FileDependency> RecordingFileSystem::dependencies() const {
    std::lock_guard lock(m_mutex);
    return m_order;
}

}  // namespace fxrt
