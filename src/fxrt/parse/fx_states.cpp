#include "fxrt/parse/fx_states.h"

#include <cctype>

namespace fxrt {
namespace {

using K = StateValueKind;

#define RS(name, kind, stmt) \
    RenderStateSpec { name, K::kind, [](RenderState& s, const DecodedValue& v) { stmt; } }

const RenderStateSpec kRenderStates[] = {
    RS("ZEnable", Bool, s.zEnable = v.b),
    RS("ZWriteEnable", Bool, s.zWriteEnable = v.b),
    RS("ZFunc", Compare, s.zFunc = CompareFunc(v.e)),
    RS("CullMode", Cull, s.cullMode = CullMode(v.e)),
    RS("FillMode", Fill, s.fillMode = FillMode(v.e)),
    RS("DepthBias", Float, s.depthBias = float(v.number)),
    RS("SlopeScaleDepthBias", Float, s.slopeScaleDepthBias = float(v.number)),
    RS("ScissorTestEnable", Bool, s.scissorTestEnable = v.b),
    RS("AlphaBlendEnable", Bool, s.alphaBlendEnable = v.b),
    RS("SeparateAlphaBlendEnable", Bool, s.separateAlphaBlendEnable = v.b),
    RS("SrcBlend", Blend, s.srcBlend = Blend(v.e)),
    RS("DestBlend", Blend, s.destBlend = Blend(v.e)),
    RS("BlendOp", BlendOp, s.blendOp = BlendOp(v.e)),
    RS("SrcBlendAlpha", Blend, s.srcBlendAlpha = Blend(v.e)),
    RS("DestBlendAlpha", Blend, s.destBlendAlpha = Blend(v.e)),
    RS("BlendOpAlpha", BlendOp, s.blendOpAlpha = BlendOp(v.e)),
    RS("BlendFactor", Color, s.blendFactor = v.color),
    RS("ColorWriteEnable", ColorMask, s.colorWriteMask = uint8_t(v.u)),
    RS("ColorWriteEnable1", ColorMask, s.targetColorWriteMask[0] = uint8_t(v.u)),
    RS("ColorWriteEnable2", ColorMask, s.targetColorWriteMask[1] = uint8_t(v.u)),
    RS("ColorWriteEnable3", ColorMask, s.targetColorWriteMask[2] = uint8_t(v.u)),
    RS("AlphaTestEnable", Bool, s.alphaTestEnable = v.b),
    RS("AlphaFunc", Compare, s.alphaFunc = CompareFunc(v.e)),
    RS("AlphaRef", AlphaRef, s.alphaRef = float(v.number)),
    RS("StencilEnable", Bool, s.stencilEnable = v.b),
    RS("StencilFunc", Compare, s.stencilFront.func = CompareFunc(v.e)),
    RS("StencilRef", UInt, s.stencilRef = v.u),
    RS("StencilMask", UInt, s.stencilMask = v.u),
    RS("StencilWriteMask", UInt, s.stencilWriteMask = v.u),
    RS("StencilFail", StencilOp, s.stencilFront.fail = StencilOp(v.e)),
    RS("StencilZFail", StencilOp, s.stencilFront.depthFail = StencilOp(v.e)),
    RS("StencilPass", StencilOp, s.stencilFront.pass = StencilOp(v.e)),
    RS("TwoSidedStencilMode", Bool, s.twoSidedStencilMode = v.b),
    RS("Ccw_StencilFunc", Compare, s.stencilBack.func = CompareFunc(v.e)),
    RS("Ccw_StencilFail", StencilOp, s.stencilBack.fail = StencilOp(v.e)),
    RS("Ccw_StencilZFail", StencilOp, s.stencilBack.depthFail = StencilOp(v.e)),
    RS("Ccw_StencilPass", StencilOp, s.stencilBack.pass = StencilOp(v.e)),
    RS("SRGBWriteEnable", Bool, s.srgbWriteEnable = v.b),
    RS("MultiSampleAntialias", Bool, s.multisampleEnable = v.b),
    RS("AntialiasedLineEnable", Bool, s.antialiasedLineEnable = v.b),
};
#undef RS

#define SS(name, kind, stmt) \
    SamplerStateSpec { name, K::kind, [](SamplerDesc& s, const DecodedValue& v) { stmt; } }

const SamplerStateSpec kSamplerStates[] = {
    {"Texture", K::Texture, nullptr},
    SS("MinFilter", Filter, (s.minFilter = Filter(v.e), v.setsMipFilter ? void(s.mipFilter = v.mipFilter) : void())),
    SS("MagFilter", Filter, s.magFilter = Filter(v.e)),
    SS("MipFilter", Filter, s.mipFilter = Filter(v.e)),
    SS("Filter", D3D10Filter, (s.minFilter = v.minFilter, s.magFilter = v.magFilter, s.mipFilter = v.mipFilter)),
    SS("AddressU", Address, s.addressU = AddressMode(v.e)),
    SS("AddressV", Address, s.addressV = AddressMode(v.e)),
    SS("AddressW", Address, s.addressW = AddressMode(v.e)),
    // FX Composer / CgFX spell the address modes the OpenGL way.
    SS("WrapS", Address, s.addressU = AddressMode(v.e)),
    SS("WrapT", Address, s.addressV = AddressMode(v.e)),
    SS("WrapR", Address, s.addressW = AddressMode(v.e)),
    SS("LODBias", Float, s.mipLodBias = float(v.number)),
    SS("BorderColor", Color, s.borderColor = v.color),
    SS("MaxAnisotropy", UInt, s.maxAnisotropy = v.u),
    SS("MipLODBias", Float, s.mipLodBias = float(v.number)),
    SS("MipMapLodBias", Float, s.mipLodBias = float(v.number)),
    SS("MaxMipLevel", UInt, s.maxMipLevel = v.u),
    SS("ComparisonFunc", Compare, s.comparisonFunc = CompareFunc(v.e)),
    SS("MinLOD", Float, s.minLod = float(v.number)),
    SS("MaxLOD", Float, s.maxLod = float(v.number)),
    SS("SRGBTexture", Bool, s.srgbTexture = v.b),
    {"ElementIndex", K::UInt, nullptr},
    {"DMapOffset", K::UInt, nullptr},
};
#undef SS

#define BS(name, kind, stmt, indexed) \
    BlockStateSpec { name, K::kind, [](StateBlock& b, const DecodedValue& v) { stmt; }, indexed }

const BlockStateSpec kBlendStates[] = {
    BS("AlphaToCoverageEnable", Bool, b.state.alphaToCoverageEnable = v.b, false),
    BS("IndependentBlendEnable", Bool, (void)v, false),
    BS("BlendEnable", Bool, b.state.alphaBlendEnable = v.b, true),
    BS("SrcBlend", Blend, b.state.srcBlend = Blend(v.e), true),
    BS("DestBlend", Blend, b.state.destBlend = Blend(v.e), true),
    BS("BlendOp", BlendOp, b.state.blendOp = BlendOp(v.e), true),
    BS("SrcBlendAlpha", Blend, b.state.srcBlendAlpha = Blend(v.e), true),
    BS("DestBlendAlpha", Blend, b.state.destBlendAlpha = Blend(v.e), true),
    BS("BlendOpAlpha", BlendOp, b.state.blendOpAlpha = BlendOp(v.e), true),
    BS("RenderTargetWriteMask", ColorMask, b.state.colorWriteMask = uint8_t(v.u), true),
};
const BlockStateSpec kDepthStencilStates[] = {
    BS("DepthEnable", Bool, b.state.zEnable = v.b, false),
    BS("DepthWriteMask", DepthWriteMask, b.state.zWriteEnable = v.b, false),
    BS("DepthFunc", Compare, b.state.zFunc = CompareFunc(v.e), false),
    BS("StencilEnable", Bool, b.state.stencilEnable = v.b, false),
    BS("StencilReadMask", UInt, b.state.stencilMask = v.u, false),
    BS("StencilWriteMask", UInt, b.state.stencilWriteMask = v.u, false),
    BS("FrontFaceStencilFail", StencilOp, b.state.stencilFront.fail = StencilOp(v.e), false),
    BS("FrontFaceStencilDepthFail", StencilOp, b.state.stencilFront.depthFail = StencilOp(v.e), false),
    BS("FrontFaceStencilPass", StencilOp, b.state.stencilFront.pass = StencilOp(v.e), false),
    BS("FrontFaceStencilFunc", Compare, b.state.stencilFront.func = CompareFunc(v.e), false),
    BS("BackFaceStencilFail", StencilOp, b.state.stencilBack.fail = StencilOp(v.e), false),
    BS("BackFaceStencilDepthFail", StencilOp, b.state.stencilBack.depthFail = StencilOp(v.e), false),
    BS("BackFaceStencilPass", StencilOp, b.state.stencilBack.pass = StencilOp(v.e), false),
    BS("BackFaceStencilFunc", Compare, b.state.stencilBack.func = CompareFunc(v.e), false),
};
const BlockStateSpec kRasterizerStates[] = {
    BS("FillMode", Fill, b.state.fillMode = FillMode(v.e), false),
    BS("CullMode", D3D10Cull, b.d3d10Cull = v.e + 1, false),
    BS("FrontCounterClockwise", Bool, b.frontCounterClockwise = v.b, false),
    BS("DepthBias", Float, b.state.depthBias = float(v.number), false),
    BS("DepthBiasClamp", Float,
       if (v.number != 0) b.unsupported.push_back({b.location, "DepthBiasClamp has no OpenGL 4.5 equivalent"}),
       false),
    BS("SlopeScaledDepthBias", Float, b.state.slopeScaleDepthBias = float(v.number), false),
    BS("DepthClipEnable", Bool, b.state.depthClipEnable = v.b, false),
    BS("ScissorEnable", Bool, b.state.scissorTestEnable = v.b, false),
    BS("MultisampleEnable", Bool, b.state.multisampleEnable = v.b, false),
    BS("AntialiasedLineEnable", Bool, b.state.antialiasedLineEnable = v.b, false),
};
#undef BS

// Pass states of D3D9 that have no meaning on a shader-based GL pipeline.
const std::string_view kFixedFunction[] = {
    "Lighting", "SpecularEnable", "FogEnable", "FogColor", "FogTableMode", "FogStart", "FogEnd",
    "FogDensity", "FogVertexMode", "RangeFogEnable", "Ambient", "AmbientMaterialSource",
    "DiffuseMaterialSource", "SpecularMaterialSource", "EmissiveMaterialSource", "ColorVertex",
    "LocalViewer", "NormalizeNormals", "VertexBlend", "IndexedVertexBlendEnable", "TweenFactor",
    "PointSize", "PointSize_Min", "PointSize_Max", "PointSpriteEnable", "PointScaleEnable",
    "PointScale_A", "PointScale_B", "PointScale_C", "MultiSampleMask", "PatchEdgeStyle",
    "DebugMonitorToken", "PositionDegree", "NormalDegree", "AdaptiveTess_X", "AdaptiveTess_Y",
    "AdaptiveTess_Z", "AdaptiveTess_W", "EnableAdaptiveTessellation", "MinTessellationLevel",
    "MaxTessellationLevel", "Clipping", "ClipPlaneEnable", "ClipPlane", "Wrap0", "Wrap1", "Wrap2",
    "Wrap3", "Wrap4", "Wrap5", "Wrap6", "Wrap7", "Wrap8", "Wrap9", "Wrap10", "Wrap11", "Wrap12",
    "Wrap13", "Wrap14", "Wrap15", "TextureFactor", "ShadeMode", "DitherEnable", "LastPixel",
    "ColorWriteEnable1", "ColorWriteEnable2", "ColorWriteEnable3", "Texture", "TexCoordIndex",
    "TextureTransform", "TextureTransformFlags", "ColorOp", "ColorArg0", "ColorArg1", "ColorArg2",
    "AlphaOp", "AlphaArg0", "AlphaArg1", "AlphaArg2", "ResultArg", "BumpEnvMat00", "BumpEnvMat01",
    "BumpEnvMat10", "BumpEnvMat11", "BumpEnvLScale", "BumpEnvLOffset", "Constant",
    "VertexShaderConstant", "VertexShaderConstant1", "VertexShaderConstant2",
    "VertexShaderConstant3", "VertexShaderConstant4", "VertexShaderConstantF",
    "VertexShaderConstantB", "VertexShaderConstantI", "PixelShaderConstant", "PixelShaderConstant1",
    "PixelShaderConstant2", "PixelShaderConstant3", "PixelShaderConstant4", "PixelShaderConstantF",
    "PixelShaderConstantB", "PixelShaderConstantI", "WorldTransform", "ViewTransform",
    "ProjectionTransform", "LightEnable", "LightType", "LightDiffuse", "LightSpecular",
    "LightAmbient", "LightPosition", "LightDirection", "LightRange", "LightFalloff",
    "LightAttenuation0", "LightAttenuation1", "LightAttenuation2", "LightTheta", "LightPhi",
    "MaterialDiffuse", "MaterialAmbient", "MaterialSpecular", "MaterialEmissive", "MaterialPower",
    "FVF", "Sampler", "SoftwareVertexProcessing", "StencilZFailCcw",
};

char lower(char c) { return char(std::tolower(static_cast<unsigned char>(c))); }

// Compare spellings ignoring case and underscores ("LESS_EQUAL" == "LessEqual").
bool sameSpelling(std::string_view a, std::string_view b) {
    size_t i = 0, j = 0;
    for (;;) {
        while (i < a.size() && a[i] == '_') ++i;
        while (j < b.size() && b[j] == '_') ++j;
        if (i == a.size() || j == b.size()) return i == a.size() && j == b.size();
        if (lower(a[i]) != lower(b[j])) return false;
        ++i, ++j;
    }
}

// "D3DCMP_LESSEQUAL" -> "LESSEQUAL", "D3D10_BLEND_SRC_ALPHA" -> "SRC_ALPHA".
std::string_view stripD3DPrefix(std::string_view s) {
    if (s.size() > 3 && lower(s[0]) == 'd' && lower(s[1]) == '3' && lower(s[2]) == 'd') {
        auto u = s.find('_');
        if (u == std::string_view::npos) return s;
        std::string_view rest = s.substr(u + 1);
        // D3D10_/D3D11_ are followed by a category (D3D10_BLEND_ZERO).
        if (u <= 5 && (s.substr(3, u - 3) == "10" || s.substr(3, u - 3) == "11")) {
            auto v = rest.find('_');
            if (v != std::string_view::npos) rest = rest.substr(v + 1);
        }
        return rest;
    }
    return s;
}

struct EnumTable {
    std::vector<std::string_view> names;
};

const std::vector<std::string_view>& namesFor(K kind) {
    static const std::vector<std::string_view> compare = enumNames<CompareFunc>();
    static const std::vector<std::string_view> blend = enumNames<Blend>();
    static const std::vector<std::string_view> blendOp = enumNames<BlendOp>();
    static const std::vector<std::string_view> stencilOp = enumNames<StencilOp>();
    static const std::vector<std::string_view> cull = enumNames<CullMode>();
    static const std::vector<std::string_view> fill = enumNames<FillMode>();
    static const std::vector<std::string_view> filter = enumNames<Filter>();
    static const std::vector<std::string_view> address = enumNames<AddressMode>();
    static const std::vector<std::string_view> d3d10Cull = {"NONE", "FRONT", "BACK"};
    static const std::vector<std::string_view> depthWrite = {"ZERO", "ALL"};
    static const std::vector<std::string_view> none;
    switch (kind) {
        case K::Compare: return compare;
        case K::Blend: return blend;
        case K::BlendOp: return blendOp;
        case K::StencilOp: return stencilOp;
        case K::Cull: return cull;
        case K::Fill: return fill;
        case K::Filter: return filter;
        case K::Address: return address;
        case K::D3D10Cull: return d3d10Cull;
        case K::DepthWriteMask: return depthWrite;
        default: return none;
    }
}

template <class Spec, size_t N>
const Spec* findIn(const Spec (&table)[N], std::string_view name) {
    for (const auto& spec : table)
        if (equalsIgnoreCase(spec.name, name)) return &spec;
    return nullptr;
}

}  // namespace

const RenderStateSpec* findRenderState(std::string_view name) { return findIn(kRenderStates, name); }
const SamplerStateSpec* findSamplerState(std::string_view name) { return findIn(kSamplerStates, name); }

const BlockStateSpec* findBlockState(StateBlock::Kind kind, std::string_view name) {
    switch (kind) {
        case StateBlock::Blend: return findIn(kBlendStates, name);
        case StateBlock::DepthStencil: return findIn(kDepthStencilStates, name);
        case StateBlock::Rasterizer: return findIn(kRasterizerStates, name);
    }
    return nullptr;
}

bool isFixedFunctionState(std::string_view name) {
    for (auto n : kFixedFunction)
        if (equalsIgnoreCase(n, name)) return true;
    return false;
}

std::vector<std::string_view> renderStateNames() {
    std::vector<std::string_view> out;
    for (const auto& s : kRenderStates) out.push_back(s.name);
    for (auto n : kFixedFunction) out.push_back(n);
    out.push_back("VertexShader");
    out.push_back("PixelShader");
    return out;
}

std::vector<std::string_view> samplerStateNames() {
    std::vector<std::string_view> out;
    for (const auto& s : kSamplerStates) out.push_back(s.name);
    return out;
}

std::vector<std::string_view> blockStateNames(StateBlock::Kind kind) {
    std::vector<std::string_view> out;
    auto add = [&](const auto& table) {
        for (const auto& s : table) out.push_back(s.name);
    };
    switch (kind) {
        case StateBlock::Blend: add(kBlendStates); break;
        case StateBlock::DepthStencil: add(kDepthStencilStates); break;
        case StateBlock::Rasterizer: add(kRasterizerStates); break;
    }
    return out;
}

int decodeEnumName(StateValueKind kind, std::string_view spelling) {
    std::string_view s = stripD3DPrefix(spelling);
    const auto& names = namesFor(kind);
    for (size_t i = 0; i < names.size(); ++i)
        if (sameSpelling(names[i], s)) return int(i);
    // D3D10 names the not-quite-matching ones differently.
    if (kind == K::Blend) {
        if (sameSpelling(s, "INV_SRC1_COLOR") || sameSpelling(s, "SRC1_COLOR")) return -1;
    }
    if (kind == K::Compare && sameSpelling(s, "NOT_EQUAL")) return int(CompareFunc::NotEqual);
    if (kind == K::Address) {  // OpenGL's names (FX Composer's WrapS/WrapT/WrapR)
        static const std::pair<std::string_view, AddressMode> gl[] = {
            {"Repeat", AddressMode::Wrap},          {"ClampToEdge", AddressMode::Clamp},
            {"ClampToBorder", AddressMode::Border}, {"MirroredRepeat", AddressMode::Mirror},
            {"MirrorClampToEdge", AddressMode::MirrorOnce},
        };
        for (auto [name, mode] : gl)
            if (sameSpelling(name, s)) return int(mode);
    }
    return -1;
}

bool decodeGlFilter(std::string_view spelling, Filter& filter, std::optional<Filter>& mip) {
    struct Gl {
        std::string_view name;
        Filter filter;
        std::optional<Filter> mip;
    };
    static const Gl names[] = {
        {"Nearest", Filter::Point, Filter::None},
        {"NearestMipMapNearest", Filter::Point, Filter::Point},
        {"LinearMipMapNearest", Filter::Linear, Filter::Point},
        {"NearestMipMapLinear", Filter::Point, Filter::Linear},
        {"LinearMipMapLinear", Filter::Linear, Filter::Linear},
    };
    for (const auto& n : names)
        if (sameSpelling(n.name, spelling)) {
            filter = n.filter;
            mip = n.mip;
            return true;
        }
    return false;
}

int decodeEnumNumber(StateValueKind kind, int64_t n) {
    switch (kind) {
        case K::Compare: return n >= 1 && n <= 8 ? int(n - 1) : -1;
        case K::Blend:
            if (n >= 1 && n <= 11) return int(n - 1);
            if (n == 14) return int(Blend::BlendFactor);
            if (n == 15) return int(Blend::InvBlendFactor);
            return -1;
        case K::BlendOp: return n >= 1 && n <= 5 ? int(n - 1) : -1;
        case K::StencilOp: return n >= 1 && n <= 8 ? int(n - 1) : -1;
        case K::Cull: return n >= 1 && n <= 3 ? int(n - 1) : -1;
        case K::Fill: return n >= 1 && n <= 3 ? int(n - 1) : -1;
        case K::Filter: return n >= 0 && n <= 3 ? int(n) : -1;
        case K::Address: return n >= 1 && n <= 5 ? int(n - 1) : -1;
        case K::D3D10Cull: return n >= 1 && n <= 3 ? int(n - 1) : -1;
        case K::DepthWriteMask: return n == 0 || n == 1 ? int(n) : -1;
        default: return -1;
    }
}

std::vector<std::string_view> enumSpellings(StateValueKind kind) { return namesFor(kind); }

bool decodeD3D10Filter(std::string_view spelling, DecodedValue& out) {
    std::string s;
    for (char c : stripD3DPrefix(spelling)) s += char(std::toupper(static_cast<unsigned char>(c)));
    out.comparison = false;
    if (s.rfind("COMPARISON_", 0) == 0) {
        out.comparison = true;
        s = s.substr(11);
    }
    if (s == "ANISOTROPIC") {
        out.minFilter = out.magFilter = Filter::Anisotropic;
        out.mipFilter = Filter::Linear;
        return true;
    }
    // MIN_POINT_MAG_MIP_LINEAR: targets collect until a filter word assigns them.
    bool pendMin = false, pendMag = false, pendMip = false, setMin = false, setMag = false, setMip = false;
    size_t start = 0;
    while (start <= s.size()) {
        size_t end = s.find('_', start);
        if (end == std::string::npos) end = s.size();
        std::string word = s.substr(start, end - start);
        if (word == "MIN") pendMin = true;
        else if (word == "MAG") pendMag = true;
        else if (word == "MIP") pendMip = true;
        else if (word == "POINT" || word == "LINEAR") {
            Filter f = word == "POINT" ? Filter::Point : Filter::Linear;
            if (!pendMin && !pendMag && !pendMip) return false;
            if (pendMin) out.minFilter = f, setMin = true;
            if (pendMag) out.magFilter = f, setMag = true;
            if (pendMip) out.mipFilter = f, setMip = true;
            pendMin = pendMag = pendMip = false;
        } else {
            return false;
        }
        start = end + 1;
    }
    return setMin && setMag && setMip && !pendMin && !pendMag && !pendMip;
}

bool decodeD3D10Filter(int64_t n, DecodedValue& out) {
    if (n < 0 || n > 0xD5) return false;
    out.comparison = (n & 0x80) != 0;
    int64_t f = n & 0x7F;
    if (f == 0x55) {
        out.minFilter = out.magFilter = Filter::Anisotropic;
        out.mipFilter = Filter::Linear;
        return true;
    }
    if (f & ~0x15) return false;
    out.mipFilter = (f & 0x01) ? Filter::Linear : Filter::Point;
    out.magFilter = (f & 0x04) ? Filter::Linear : Filter::Point;
    out.minFilter = (f & 0x10) ? Filter::Linear : Filter::Point;
    return true;
}

void finishStateBlock(StateBlock& block) {
    RenderState& s = block.state;
    switch (block.kind) {
        case StateBlock::Blend:
            // D3D10 blends alpha with its own factors always (D3D9's separate alpha mode).
            if (!s.alphaToCoverageEnable) s.alphaToCoverageEnable = false;
            if (!s.alphaBlendEnable) s.alphaBlendEnable = false;
            s.separateAlphaBlendEnable = true;
            if (!s.srcBlend) s.srcBlend = Blend::One;
            if (!s.destBlend) s.destBlend = Blend::Zero;
            if (!s.blendOp) s.blendOp = BlendOp::Add;
            if (!s.srcBlendAlpha) s.srcBlendAlpha = Blend::One;
            if (!s.destBlendAlpha) s.destBlendAlpha = Blend::Zero;
            if (!s.blendOpAlpha) s.blendOpAlpha = BlendOp::Add;
            if (!s.colorWriteMask) s.colorWriteMask = 0x0F;
            // D3D10: every target has its own enable and mask, off and all channels by default.
            for (auto& enable : s.targetBlendEnable)
                if (!enable) enable = false;
            for (auto& mask : s.targetColorWriteMask)
                if (!mask) mask = 0x0F;
            break;
        case StateBlock::DepthStencil:
            if (!s.zEnable) s.zEnable = true;
            if (!s.zWriteEnable) s.zWriteEnable = true;
            if (!s.zFunc) s.zFunc = CompareFunc::Less;
            if (!s.stencilEnable) s.stencilEnable = false;
            if (!s.stencilMask) s.stencilMask = 0xFF;
            if (!s.stencilWriteMask) s.stencilWriteMask = 0xFF;
            for (StencilFace* face : {&s.stencilFront, &s.stencilBack}) {
                if (!face->func) face->func = CompareFunc::Always;
                if (!face->fail) face->fail = StencilOp::Keep;
                if (!face->depthFail) face->depthFail = StencilOp::Keep;
                if (!face->pass) face->pass = StencilOp::Keep;
            }
            s.twoSidedStencilMode = true;  // D3D10 always has separate front/back stencil
            break;
        case StateBlock::Rasterizer:
            if (!s.fillMode) s.fillMode = FillMode::Solid;
            // D3D10 FrontCounterClockwise=FALSE: clockwise is front, as in D3D9. Culling the back
            // then culls counter-clockwise faces (D3D9 CCW), culling the front culls CW.
            if (block.d3d10Cull == 1) s.cullMode = CullMode::None;
            else if (block.d3d10Cull == 2) s.cullMode = block.frontCounterClockwise ? CullMode::CCW : CullMode::CW;
            else s.cullMode = block.frontCounterClockwise ? CullMode::CW : CullMode::CCW;
            if (!s.depthBias) s.depthBias = 0.0f;
            if (!s.slopeScaleDepthBias) s.slopeScaleDepthBias = 0.0f;
            if (!s.depthClipEnable) s.depthClipEnable = true;
            if (!s.scissorTestEnable) s.scissorTestEnable = false;
            if (!s.multisampleEnable) s.multisampleEnable = false;
            if (!s.antialiasedLineEnable) s.antialiasedLineEnable = false;
            break;
    }
}

void foldStateBlock(const StateBlock& block, RenderState& into) {
    const RenderState& s = block.state;
    auto take = [](auto& to, const auto& from) {
        if (from) to = from;
    };
    take(into.cullMode, s.cullMode);
    take(into.fillMode, s.fillMode);
    take(into.zEnable, s.zEnable);
    take(into.zWriteEnable, s.zWriteEnable);
    take(into.zFunc, s.zFunc);
    take(into.depthBias, s.depthBias);
    take(into.slopeScaleDepthBias, s.slopeScaleDepthBias);
    take(into.depthClipEnable, s.depthClipEnable);
    take(into.scissorTestEnable, s.scissorTestEnable);
    take(into.alphaBlendEnable, s.alphaBlendEnable);
    take(into.separateAlphaBlendEnable, s.separateAlphaBlendEnable);
    take(into.srcBlend, s.srcBlend);
    take(into.destBlend, s.destBlend);
    take(into.srcBlendAlpha, s.srcBlendAlpha);
    take(into.destBlendAlpha, s.destBlendAlpha);
    take(into.blendOp, s.blendOp);
    take(into.blendOpAlpha, s.blendOpAlpha);
    take(into.blendFactor, s.blendFactor);
    take(into.colorWriteMask, s.colorWriteMask);
    for (size_t i = 0; i < s.targetBlendEnable.size(); ++i) {
        take(into.targetBlendEnable[i], s.targetBlendEnable[i]);
        take(into.targetColorWriteMask[i], s.targetColorWriteMask[i]);
    }
    take(into.alphaToCoverageEnable, s.alphaToCoverageEnable);
    take(into.stencilEnable, s.stencilEnable);
    take(into.twoSidedStencilMode, s.twoSidedStencilMode);
    take(into.stencilRef, s.stencilRef);
    take(into.stencilMask, s.stencilMask);
    take(into.stencilWriteMask, s.stencilWriteMask);
    for (auto [to, from] : {std::pair{&into.stencilFront, &s.stencilFront}, std::pair{&into.stencilBack, &s.stencilBack}}) {
        take(to->func, from->func);
        take(to->fail, from->fail);
        take(to->depthFail, from->depthFail);
        take(to->pass, from->pass);
    }
    take(into.multisampleEnable, s.multisampleEnable);
    take(into.antialiasedLineEnable, s.antialiasedLineEnable);
}

}  // namespace fxrt
