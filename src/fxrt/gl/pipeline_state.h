// fxrt gl: a pass's complete fixed-function state in GL terms, and the D3D -> GL mapping.
//
// resolvePipelineState() turns a model RenderState (optionals: unset = Direct3D 9 default)
// into a PipelineState with every field set, once at effect load; the state cache then
// applies it whole, so a pass never inherits state from the pass drawn before it.
// resolveSamplerState() does the same for sampler_state blocks (D3D9 defaults, or D3D10's
// for `SamplerState S {...}`). The glXxx() mapping functions are table-driven and tested.
//
// Winding: the runtime draws with glClipControl(GL_UPPER_LEFT, ...) and sets glFrontFace
// so that GL's front face is D3D's front face (clockwise as seen in the image); D3D
// CullMode CCW (the default) then culls GL_BACK, CW culls GL_FRONT.
#pragma once

#include <GL/glcorearb.h>

#include <array>
#include <cstdint>

#include "fxrt/model/effect_desc.h"

namespace fxrt::gl {

struct StencilFaceState {
    GLenum func = GL_ALWAYS;
    GLenum fail = GL_KEEP, depthFail = GL_KEEP, pass = GL_KEEP;
    GLint ref = 0;
    GLuint mask = 0xFFFFFFFFu;
    GLuint writeMask = 0xFFFFFFFFu;
    friend bool operator==(const StencilFaceState&, const StencilFaceState&) = default;
};

struct PipelineState {
    bool cullEnable = true;
    GLenum cullFace = GL_BACK;  // with frontFace below: D3D CCW
    GLenum polygonMode = GL_FILL;
    bool depthTest = true;
    bool depthWrite = true;
    GLenum depthFunc = GL_LEQUAL;
    bool depthClamp = false;   // D3D10 DepthClipEnable = false
    float polygonOffsetFactor = 0.0f, polygonOffsetUnits = 0.0f;  // enabled when either != 0
    bool scissorTest = false;
    // Draw buffers 0..7: blending on and the channels written (bit 0 red .. bit 3 alpha).
    // D3D9 gives every target target 0's; D3D10 blend states each their own.
    std::array<bool, 8> blend{};
    GLenum srcRgb = GL_ONE, dstRgb = GL_ZERO, srcAlpha = GL_ONE, dstAlpha = GL_ZERO;
    GLenum equationRgb = GL_FUNC_ADD, equationAlpha = GL_FUNC_ADD;
    std::array<float, 4> blendColor = {1, 1, 1, 1};
    std::array<uint8_t, 8> colorMask{0xF, 0xF, 0xF, 0xF, 0xF, 0xF, 0xF, 0xF};
    bool anyBlend() const;
    bool alphaToCoverage = false;
    bool stencilTest = false;
    StencilFaceState stencilFront, stencilBack;
    bool framebufferSrgb = false;
    // GL_CLIP_DISTANCE0 .. n-1 enabled: the pass's last stage before the rasteriser writes
    // n clip distances (HLSL SV_ClipDistance; D3D clips by them whenever they are written,
    // GL only where enabled). Set from the pass's GLSL, not from render state.
    uint8_t clipDistances = 0;
    friend bool operator==(const PipelineState&, const PipelineState&) = default;
};

// GL_FRONT_FACE value that makes GL's front face D3D's (clockwise in the image) under
// the runtime's glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE).
GLenum d3dFrontFaceWinding();

PipelineState resolvePipelineState(const RenderState& state);

// A full-screen quad the host draws (Draw=Buffer, a post-process pass's screen-space vertex
// shader) is drawn as post-processing hosts draw theirs (XNA/MonoGame's DepthStencilState.None
// and CullNone, DigitalRune's full-screen quads, FX Composer's Draw=Buffer): no culling and
// no depth test or write, where the pass sets none of them itself. A quad that wrote depth
// hid every far-plane sky pass after it; a vertex shader that flips y culled the quad.
void useHostQuadStates(PipelineState& pipeline, const RenderState& state);

struct SamplerState {
    GLenum minFilter = GL_NEAREST, magFilter = GL_NEAREST;
    GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
    std::array<float, 4> borderColor = {0, 0, 0, 0};
    float maxAnisotropy = 1.0f;
    float lodBias = 0.0f;
    float minLod = 0.0f;  // D3D9 MaxMipLevel: the most detailed level used
    bool compare = false;
    GLenum compareFunc = GL_NEVER;
    friend bool operator==(const SamplerState&, const SamplerState&) = default;
};

SamplerState resolveSamplerState(const SamplerDesc& sampler);

GLenum glCompareFunc(CompareFunc f);
GLenum glBlendFactor(Blend b);
GLenum glBlendEquation(BlendOp op);
GLenum glStencilOp(StencilOp op);
GLenum glPolygonMode(FillMode m);
GLenum glAddressMode(AddressMode m);
// D3D Min/Mip filter pair to a GL minification filter (mip None = no mipmapping).
GLenum glMinFilter(Filter min, Filter mip);
GLenum glMagFilter(Filter mag);

}  // namespace fxrt::gl
