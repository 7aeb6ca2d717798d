// fxrt gl (internal): the GL resources an Effect owns, shared by Effect and Pass.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/gl/host_target.h"
#include "fxrt/gl/parameter_store.h"
#include "fxrt/gl/semantic_binding.h"

namespace fxrt::gl {

// The viewport a frame's passes get (VIEWPORTPIXELSIZE, viewport-sized targets, the pixel
// quad): FrameContext::viewportSize when set, else the host target's size, else the default
// framebuffer's.
inline glm::uvec2 frameViewport(const FrameContext& frame, const Device& device) {
    if (frame.viewportSize.x != 0 && frame.viewportSize.y != 0) return frame.viewportSize;
    if (frame.target) return {frame.target->width(), frame.target->height()};
    return {device.defaultFramebufferWidth(), device.defaultFramebufferHeight()};
}

struct TextureSlot {
    Object own;          // loaded file or render-target storage
    Object hostFile;     // loaded by setTexture(name, path)
    std::string hostPath;
    uint32_t host = 0;   // host-owned GL texture
    bool error = false;  // falls back to the error texture
    bool fileFailed = false;  // ... because the file the effect names could not be used
    TextureKind kind = TextureKind::Texture2D;
    // Render targets.
    bool renderTarget = false;
    bool depth = false;
    GLenum target = GL_TEXTURE_2D;
    GLenum format = GL_RGBA8;
    uint32_t width = 0, height = 0, layers = 1, levels = 1;

    GLuint name(const Device& device, TextureKind samplerKind) const {
        if (host) return host;
        if (hostFile) return hostFile.name();
        if (own) return own.name();
        return device.errorTexture(samplerKind);
    }
};

struct Effect::Impl {
    ParameterStore store;
    std::vector<Object> samplers;      // per EffectDesc::samplers
    std::vector<TextureSlot> textures;  // per EffectDesc::textures
    GLuint texturelessSamplerImage = 0;  // Effect::setTexturelessSamplerImage
    std::vector<std::pair<uint32_t, HostBinding>> semantics;
    std::vector<PixelToTexelConversion> pixelToTexel;  // set with the semantics, every frame
    // FBOs by their attachments (colour textures and layers, then depth), for passes and Script steps.
    std::vector<std::pair<std::vector<int64_t>, Object>> framebuffers;
    glm::uvec2 renderTargetViewport{0, 0};
    glm::uvec2 lastViewport{0, 0};
    std::vector<std::vector<float>> semanticScratch;

    // (Re)creates viewport-ratio targets for this viewport; drops stale FBOs.
    // Creates the viewport-sized targets for `viewport`; false (and `error`) when every
    // target together would pass EffectOptions::maxRenderTargetBytes at that size.
    bool sizeRenderTargets(Device& device, const EffectDesc& desc, glm::uvec2 viewport, std::string& error);
    uint64_t renderTargetBudget = 1ull << 30;
    void createRenderTarget(Device& device, TextureSlot& slot);
    GLuint framebufferFor(Device& device, const PassTargets& targets, Diagnostics& diagnostics, const std::string& where);
    // Binds the framebuffer of `targets` (nullptr or no attachments: the frame's host target)
    // and its viewport; `fbo` and `size` say which. False (a diagnostic) when incomplete.
    bool bindTargets(Device& device, const FrameContext& frame, const PassTargets* targets, Diagnostics& diagnostics,
                     const std::string& where, GLuint& fbo, glm::uvec2& size);
    void clear(Device& device, GLuint fbo, size_t colorTargets, const std::optional<std::array<float, 4>>& color,
               std::optional<float> depth, std::optional<uint32_t> stencil);
};

// Capped so a per-draw problem cannot grow diagnostics without bound.
void reportOnce(Diagnostics& diagnostics, Severity severity, const SourceLocation& location, std::string message);

}  // namespace fxrt::gl
