#include "fxrt/parse/finish_effect.h"

#include <fmt/format.h>

#include "fxrt/model/host_semantics.h"
#include "fxrt/model/pixel_formats.h"

namespace fxrt {

namespace {

// `float4x4 M : WorldViewProjecton;` renders black on any host: say so where it is written.
void reportMisspeltSemantics(const EffectDesc& effect, Diagnostics& diagnostics) {
    for (const auto& p : effect.parameters) {
        if (p.semantic.empty() || !p.type.isNumeric()) continue;
        const std::string near = likelyMisspeltHostSemantic(p.semantic);
        if (near.empty()) continue;
        diagnostics.warning(p.location, fmt::format("semantic '{}' of parameter '{}' is not one the host binds; did you mean "
                                                    "'{}'? ('{}' keeps {})",
                                                    p.semantic, p.name, near, p.name,
                                                    p.defaultValue ? "its default value" : "zeros unless it is set"));
    }
}

}  // namespace

void finishEffect(EffectDesc& effect, const LoadOptions& options, Diagnostics& diagnostics,
                  const std::vector<ObjectMacro>& macros) {
    resolveHostBindings(effect, macros);
    reportMisspeltSemantics(effect, diagnostics);
    uint64_t total = 0;
    for (const auto& t : effect.textures) {
        if (!t.renderTarget || t.renderTarget->sizeFromViewport) continue;
        total += renderTargetBytes(*t.renderTarget, 0, 0);
        if (total > options.limits.maxRenderTargetBytes) {
            diagnostics.error(t.location, fmt::format("render targets need {} bytes with '{}', more than the limit of {} "
                                                      "(maxRenderTargetBytes)",
                                                      total, t.name, options.limits.maxRenderTargetBytes));
            return;
        }
    }
}

}  // namespace fxrt
