#include "fxrt/gl/pipeline_state.h"

#include <algorithm>

namespace fxrt::gl {

GLenum d3dFrontFaceWinding() {
    // Measured by tests/gl (D3DCullModesCullTheRightWinding): under
    // glClipControl(GL_UPPER_LEFT) Mesa computes facing in the flipped window space, so a
    // triangle that is clockwise in the read-back image (the D3D screen) is GL_CW.
    return GL_CW;
}

GLenum glCompareFunc(CompareFunc f) {
    switch (f) {
        case CompareFunc::Never: return GL_NEVER;
        case CompareFunc::Less: return GL_LESS;
        case CompareFunc::Equal: return GL_EQUAL;
        case CompareFunc::LessEqual: return GL_LEQUAL;
        case CompareFunc::Greater: return GL_GREATER;
        case CompareFunc::NotEqual: return GL_NOTEQUAL;
        case CompareFunc::GreaterEqual: return GL_GEQUAL;
        case CompareFunc::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum glBlendFactor(Blend b) {
    switch (b) {
        case Blend::Zero: return GL_ZERO;
        case Blend::One: return GL_ONE;
        case Blend::SrcColor: return GL_SRC_COLOR;
        case Blend::InvSrcColor: return GL_ONE_MINUS_SRC_COLOR;
        case Blend::SrcAlpha: return GL_SRC_ALPHA;
        case Blend::InvSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
        case Blend::DestAlpha: return GL_DST_ALPHA;
        case Blend::InvDestAlpha: return GL_ONE_MINUS_DST_ALPHA;
        case Blend::DestColor: return GL_DST_COLOR;
        case Blend::InvDestColor: return GL_ONE_MINUS_DST_COLOR;
        case Blend::SrcAlphaSat: return GL_SRC_ALPHA_SATURATE;
        case Blend::BlendFactor: return GL_CONSTANT_COLOR;
        case Blend::InvBlendFactor: return GL_ONE_MINUS_CONSTANT_COLOR;
    }
    return GL_ONE;
}

GLenum glBlendEquation(BlendOp op) {
    switch (op) {
        case BlendOp::Add: return GL_FUNC_ADD;
        case BlendOp::Subtract: return GL_FUNC_SUBTRACT;
        case BlendOp::RevSubtract: return GL_FUNC_REVERSE_SUBTRACT;
        case BlendOp::Min: return GL_MIN;
        case BlendOp::Max: return GL_MAX;
    }
    return GL_FUNC_ADD;
}

GLenum glStencilOp(StencilOp op) {
    switch (op) {
        case StencilOp::Keep: return GL_KEEP;
        case StencilOp::Zero: return GL_ZERO;
        case StencilOp::Replace: return GL_REPLACE;
        case StencilOp::IncrSat: return GL_INCR;  // D3D INCRSAT clamps, as GL_INCR does
        case StencilOp::DecrSat: return GL_DECR;
        case StencilOp::Invert: return GL_INVERT;
        case StencilOp::Incr: return GL_INCR_WRAP;  // D3D INCR wraps
        case StencilOp::Decr: return GL_DECR_WRAP;
    }
    return GL_KEEP;
}

GLenum glPolygonMode(FillMode m) {
    switch (m) {
        case FillMode::Point: return GL_POINT;
        case FillMode::Wireframe: return GL_LINE;
        case FillMode::Solid: return GL_FILL;
    }
    return GL_FILL;
}

GLenum glAddressMode(AddressMode m) {
    switch (m) {
        case AddressMode::Wrap: return GL_REPEAT;
        case AddressMode::Mirror: return GL_MIRRORED_REPEAT;
        case AddressMode::Clamp: return GL_CLAMP_TO_EDGE;
        case AddressMode::Border: return GL_CLAMP_TO_BORDER;
        case AddressMode::MirrorOnce: return GL_MIRROR_CLAMP_TO_EDGE;
    }
    return GL_REPEAT;
}

GLenum glMinFilter(Filter min, Filter mip) {
    const bool linear = min == Filter::Linear || min == Filter::Anisotropic;
    switch (mip) {
        case Filter::None: return linear ? GL_LINEAR : GL_NEAREST;
        case Filter::Point: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
        case Filter::Linear:
        case Filter::Anisotropic: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    }
    return GL_NEAREST;
}

GLenum glMagFilter(Filter mag) {
    return mag == Filter::Linear || mag == Filter::Anisotropic ? GL_LINEAR : GL_NEAREST;
}

namespace {

StencilFaceState resolveFace(const StencilFace& face, const RenderState& s) {
    StencilFaceState out;
    out.func = glCompareFunc(face.func.value_or(CompareFunc::Always));
    out.fail = glStencilOp(face.fail.value_or(StencilOp::Keep));
    out.depthFail = glStencilOp(face.depthFail.value_or(StencilOp::Keep));
    out.pass = glStencilOp(face.pass.value_or(StencilOp::Keep));
    out.ref = GLint(s.stencilRef.value_or(0));
    out.mask = s.stencilMask.value_or(0xFFFFFFFFu);
    out.writeMask = s.stencilWriteMask.value_or(0xFFFFFFFFu);
    return out;
}

}  // namespace

bool PipelineState::anyBlend() const {
    return std::any_of(blend.begin(), blend.end(), [](bool b) { return b; });
}

PipelineState resolvePipelineState(const RenderState& s) {
    PipelineState p;
    const CullMode cull = s.cullMode.value_or(CullMode::CCW);
    p.cullEnable = cull != CullMode::None;
    // GL's front face is set to D3D's front (clockwise): D3D CCW culls the back.
    p.cullFace = cull == CullMode::CW ? GL_FRONT : GL_BACK;
    p.polygonMode = glPolygonMode(s.fillMode.value_or(FillMode::Solid));
    p.depthTest = s.zEnable.value_or(true);
    p.depthWrite = s.zWriteEnable.value_or(true);
    p.depthFunc = glCompareFunc(s.zFunc.value_or(CompareFunc::LessEqual));
    p.depthClamp = !s.depthClipEnable.value_or(true);
    // D3D9 DepthBias is in depth-range units; GL units are the 24-bit resolvable step.
    p.polygonOffsetUnits = s.depthBias.value_or(0.0f) * 16777215.0f;
    p.polygonOffsetFactor = s.slopeScaleDepthBias.value_or(0.0f);
    p.scissorTest = s.scissorTestEnable.value_or(false);
    p.blend[0] = s.alphaBlendEnable.value_or(false);
    p.colorMask[0] = s.colorWriteMask.value_or(0xF) & 0xF;
    for (size_t i = 1; i < p.blend.size(); ++i) {
        p.blend[i] = s.targetBlendEnable[i - 1].value_or(p.blend[0]);
        p.colorMask[i] = s.targetColorWriteMask[i - 1].value_or(p.colorMask[0]) & 0xF;
    }
    p.srcRgb = glBlendFactor(s.srcBlend.value_or(Blend::One));
    p.dstRgb = glBlendFactor(s.destBlend.value_or(Blend::Zero));
    p.equationRgb = glBlendEquation(s.blendOp.value_or(BlendOp::Add));
    if (s.separateAlphaBlendEnable.value_or(false)) {
        p.srcAlpha = glBlendFactor(s.srcBlendAlpha.value_or(Blend::One));
        p.dstAlpha = glBlendFactor(s.destBlendAlpha.value_or(Blend::Zero));
        p.equationAlpha = glBlendEquation(s.blendOpAlpha.value_or(BlendOp::Add));
    } else {
        p.srcAlpha = p.srcRgb;
        p.dstAlpha = p.dstRgb;
        p.equationAlpha = p.equationRgb;
    }
    p.blendColor = s.blendFactor.value_or(std::array<float, 4>{1, 1, 1, 1});
    p.alphaToCoverage = s.alphaToCoverageEnable.value_or(false);
    p.stencilTest = s.stencilEnable.value_or(false);
    p.stencilFront = resolveFace(s.stencilFront, s);
    // D3D9: without TwoSidedStencilMode both faces use the (front) Stencil* states.
    p.stencilBack = s.twoSidedStencilMode.value_or(false) ? resolveFace(s.stencilBack, s) : p.stencilFront;
    p.framebufferSrgb = s.srgbWriteEnable.value_or(false);
    return p;
}

void useHostQuadStates(PipelineState& p, const RenderState& s) {
    if (!s.cullMode) p.cullEnable = false;
    if (!s.zEnable) p.depthTest = false;
    if (!s.zWriteEnable) p.depthWrite = false;
}

SamplerState resolveSamplerState(const SamplerDesc& d) {
    SamplerState s;
    // D3D9 sampler defaults: point filtering, no mips, wrap. D3D10 SamplerState defaults:
    // MIN_MAG_MIP_LINEAR, clamp.
    const bool d3d10 = d.d3d10SamplerState;
    const Filter defaultFilter = d3d10 ? Filter::Linear : Filter::Point;
    const Filter defaultMip = d3d10 ? Filter::Linear : Filter::None;
    const AddressMode defaultAddress = d3d10 ? AddressMode::Clamp : AddressMode::Wrap;
    const Filter min = d.minFilter.value_or(defaultFilter);
    const Filter mag = d.magFilter.value_or(defaultFilter);
    const Filter mip = d.mipFilter.value_or(defaultMip);
    s.minFilter = glMinFilter(min, mip);
    s.magFilter = glMagFilter(mag);
    s.wrapS = glAddressMode(d.addressU.value_or(defaultAddress));
    s.wrapT = glAddressMode(d.addressV.value_or(defaultAddress));
    s.wrapR = glAddressMode(d.addressW.value_or(defaultAddress));
    s.borderColor = d.borderColor.value_or(std::array<float, 4>{0, 0, 0, 0});
    const bool anisotropic = min == Filter::Anisotropic || mag == Filter::Anisotropic;
    s.maxAnisotropy = anisotropic ? float(d.maxAnisotropy.value_or(d3d10 ? 16 : 1)) : 1.0f;
    if (s.maxAnisotropy < 1.0f) s.maxAnisotropy = 1.0f;
    s.lodBias = d.mipLodBias.value_or(0.0f);
    s.minLod = float(d.maxMipLevel.value_or(0));
    if (d.comparisonFunc) {
        s.compare = true;
        s.compareFunc = glCompareFunc(*d.comparisonFunc);
    }
    return s;
}

}  // namespace fxrt::gl
