#include "fxrt/parse/finish_effect.h"

#include <fmt/format.h>

#include "fxrt/model/pixel_formats.h"

namespace fxrt {

void finishEffect(EffectDesc& effect, const LoadOptions& options, Diagnostics& diagnostics) {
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
