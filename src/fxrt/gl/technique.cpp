#include "fxrt/gl/technique.h"

namespace fxrt::gl {

bool Technique::runnable() const {
    if (!m_compiledRunnable || m_passes.empty()) return false;
    for (const auto& p : m_passes)
        if (!p.runnable()) return false;
    return true;
}

Pass* Technique::findPass(std::string_view name) {
    for (auto& p : m_passes)
        if (p.name() == name) return &p;
    return nullptr;
}

}  // namespace fxrt::gl
