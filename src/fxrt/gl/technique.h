// fxrt gl: a technique: its passes by index and by name (names resolved at load).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fxrt/gl/pass.h"

namespace fxrt::gl {

class Technique {
public:
    const std::string& name() const { return m_desc->name; }
    const TechniqueDesc& desc() const { return *m_desc; }
    // Every pass linked and the compiler marked it runnable.
    bool runnable() const;
    // False when the effect was compiled without this technique (CompileOptions::techniques):
    // not an error in the file; compile again with it requested to draw it.
    bool compiled() const { return m_compiled; }
    uint32_t passCount() const { return uint32_t(m_passes.size()); }
    Pass& pass(uint32_t index) { return m_passes[index]; }
    const Pass& pass(uint32_t index) const { return m_passes[index]; }
    // nullptr when there is no pass of that name.
    Pass* findPass(std::string_view name);

    Technique(Technique&&) noexcept = default;
    Technique& operator=(Technique&&) noexcept = default;

private:
    friend class Effect;
    Technique() = default;
    const TechniqueDesc* m_desc = nullptr;
    bool m_compiledRunnable = true;
    bool m_compiled = true;
    std::vector<Pass> m_passes;
};

}  // namespace fxrt::gl
