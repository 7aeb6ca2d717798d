#include "reflection_json.h"

#include <fmt/format.h>

#include "fxrt/model/host_semantics.h"
#include "fxrt/parse/json_effect.h"
#include "fxrt/parse/sas_script.h"

namespace fxrt::cli {

using Json = nlohmann::ordered_json;

namespace {

std::string textureSuffix(TextureKind kind) {
    switch (kind) {
    case TextureKind::Unspecified: return "";
    case TextureKind::Texture1D: return "1D";
    case TextureKind::Texture2D: return "2D";
    case TextureKind::Texture3D: return "3D";
    case TextureKind::TextureCube: return "CUBE";
    case TextureKind::Texture2DArray: return "2DArray";
    }
    return "";
}

Json locationToJson(const SourceLocation& l) {
    return Json{{"file", l.file}, {"line", l.line}, {"column", l.column}};
}

Json annotationsToJson(const std::vector<Annotation>& annotations) {
    Json out = Json::array();
    for (const auto& a : annotations)
        out.push_back(Json{{"name", a.name}, {"type", typeName(a.value.type)}, {"value", valueToJson(a.value)}});
    return out;
}

template <class T> Json optionalToJson(const std::optional<T>& v) {
    if (!v) return nullptr;
    if constexpr (std::is_enum_v<T>)
        return std::string(toString(*v));
    else
        return *v;
}

Json floats4(const std::optional<std::array<float, 4>>& v) {
    if (!v) return nullptr;
    return Json::array({(*v)[0], (*v)[1], (*v)[2], (*v)[3]});
}

Json indexName(const EffectDesc& desc, uint32_t texture) {
    if (texture == kNoIndex || texture >= desc.textures.size()) return nullptr;
    return desc.textures[texture].name;
}

Json targetToJson(const EffectDesc& desc, const TargetBinding& t) {
    Json j{{"texture", indexName(desc, t.texture)}};
    j["layer"] = t.layer < 0 ? Json(nullptr) : Json(t.layer);
    return j;
}

Json reasonsToJson(const std::vector<Unsupported>& reasons) {
    Json out = Json::array();
    for (const auto& r : reasons) {
        Json j = locationToJson(r.location);
        j["reason"] = r.reason;
        out.push_back(std::move(j));
    }
    return out;
}

}  // namespace

std::string typeName(const ValueType& type) {
    std::string name;
    switch (type.base) {
    case BaseType::Texture: name = "texture" + textureSuffix(type.textureKind); break;
    case BaseType::Sampler: name = "sampler" + textureSuffix(type.textureKind); break;
    case BaseType::Struct: name = "struct"; break;
    case BaseType::String: name = "string"; break;
    default: {
        std::string_view base = toString(type.base);
        name.assign(base.begin(), base.end());
        for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (type.rows > 1)
            name += fmt::format("{}x{}", type.rows, type.columns);
        else if (type.columns > 1)
            name += std::to_string(type.columns);
    }
    }
    if (type.arraySize > 0) name += fmt::format("[{}]", type.arraySize);
    return name;
}

Json valueToJson(const Value& value) {
    if (value.type.base == BaseType::String) return value.text;
    auto number = [&](double d) -> Json {
        if (value.type.base == BaseType::Bool) return d != 0.0;
        if (value.type.base == BaseType::Int) return int64_t(d);
        if (value.type.base == BaseType::UInt) return uint64_t(d);
        return d;
    };
    const bool scalar = value.type.rows <= 1 && value.type.columns <= 1 && value.type.arraySize == 0;
    if (scalar && value.numbers.size() == 1) return number(value.numbers[0]);
    Json out = Json::array();
    for (double d : value.numbers) out.push_back(number(d));
    return out;
}

namespace {

// Which passes use each parameter ("technique/pass"), computed once for both views.
std::vector<std::vector<std::string>> passesUsingEachParameter(const CompiledEffect& effect) {
    std::vector<std::vector<std::string>> usedBy(effect.desc.parameters.size());
    for (const auto& t : effect.techniques)
        for (const auto& p : t.passes)
            for (size_t i = 0; i < p.parameterUsed.size() && i < usedBy.size(); ++i)
                if (p.parameterUsed[i]) usedBy[i].push_back(t.name + "/" + p.name);
    return usedBy;
}

Json parameterToJson(const ParameterDesc& p, const std::vector<std::string>& usedBy) {
    Json j;
    j["name"] = p.name;
    j["type"] = typeName(p.type);
    j["semantic"] = p.semantic;
    // What the host binds it to (by semantic, by the name D3D hosts set it by, or by a macro
    // naming it or some of its components: `#define ViewportSize P.xy`).
    if (const auto& b = p.hostBinding) {
        const char* by = b->source == HostBindingSource::Semantic ? "semantic"
                         : b->source == HostBindingSource::Name   ? "name"
                                                                  : "macro";
        j["hostBinding"] = Json{{"value", hostSemanticName(*b)}, {"by", by}};
        if (b->source == HostBindingSource::Macro) j["hostBinding"]["macro"] = b->macro;
        if (!b->wholeParameter())
            j["hostBinding"]["components"] = std::string("xyzw").substr(b->firstComponent, b->componentCount);
    } else
        j["hostBinding"] = nullptr;
    j["annotations"] = annotationsToJson(p.annotations);
    j["default"] = p.defaultValue ? valueToJson(*p.defaultValue) : Json(nullptr);
    j["constantBuffer"] = p.constantBuffer;
    j["shared"] = p.shared;
    j["usedBy"] = usedBy;
    j["location"] = locationToJson(p.location);
    return j;
}

Json renderTargetToJson(const RenderTargetDesc& rt) {
    Json r;
    r["kind"] = std::string(toString(rt.kind));
    r["format"] = std::string(toString(rt.format));
    if (rt.sizeFromViewport)
        r["viewportRatio"] = Json::array({rt.viewportRatio[0], rt.viewportRatio[1]});
    else
        r["size"] = Json::array({rt.width, rt.height});
    r["layers"] = rt.layers;
    r["mipLevels"] = rt.mipLevels;
    return r;
}

Json textureToJson(const TextureDesc& t) {
    Json j;
    j["name"] = t.name;
    j["kind"] = std::string(toString(t.kind));
    j["semantic"] = t.semantic;
    j["file"] = t.resourceFile;
    j["renderTarget"] = t.renderTarget ? renderTargetToJson(*t.renderTarget) : Json(nullptr);
    j["annotations"] = annotationsToJson(t.annotations);
    j["location"] = locationToJson(t.location);
    return j;
}

Json samplerToJson(const EffectDesc& desc, const SamplerDesc& s) {
    Json j;
    j["name"] = s.name;
    j["kind"] = std::string(toString(s.kind));
    j["d3d10SamplerState"] = s.d3d10SamplerState;
    j["texture"] = indexName(desc, s.texture);
    j["minFilter"] = optionalToJson(s.minFilter);
    j["magFilter"] = optionalToJson(s.magFilter);
    j["mipFilter"] = optionalToJson(s.mipFilter);
    j["addressU"] = optionalToJson(s.addressU);
    j["addressV"] = optionalToJson(s.addressV);
    j["addressW"] = optionalToJson(s.addressW);
    j["borderColor"] = floats4(s.borderColor);
    j["maxAnisotropy"] = optionalToJson(s.maxAnisotropy);
    j["mipLodBias"] = optionalToJson(s.mipLodBias);
    j["maxMipLevel"] = optionalToJson(s.maxMipLevel);
    j["comparisonFunc"] = optionalToJson(s.comparisonFunc);
    j["minLod"] = optionalToJson(s.minLod);
    j["maxLod"] = optionalToJson(s.maxLod);
    j["srgbTexture"] = optionalToJson(s.srgbTexture);
    j["annotations"] = annotationsToJson(s.annotations);
    j["location"] = locationToJson(s.location);
    return j;
}

// A Draw=Geometry pass whose vertex shader transforms nothing is drawn a full-screen quad by
// the hosts (CompiledPass::screenSpace): "clipSpace", "pixels" or "vertexId".
const char* screenSpaceName(CompiledPass::ScreenSpace screen) {
    return screen == CompiledPass::ScreenSpace::ClipSpace      ? "clipSpace"
           : screen == CompiledPass::ScreenSpace::Pixels       ? "pixels"
           : screen == CompiledPass::ScreenSpace::FromVertexId ? "vertexId"
                                                                : "no";
}

Json shaderDescsToJson(const std::vector<ShaderDesc>& shaderDescs) {
    Json shaders = Json::array();
    for (const auto& s : shaderDescs) {
        Json sj;
        sj["stage"] = std::string(toString(s.stage));
        sj["kind"] = std::string(toString(s.kind));
        sj["entry"] = s.entryPoint;
        sj["profile"] = s.profile;
        sj["uniformArguments"] = s.uniformArguments;
        sj["location"] = locationToJson(s.location);
        shaders.push_back(std::move(sj));
    }
    return shaders;
}

Json passTargetsToJson(const EffectDesc& desc, const PassTargets& tg) {
    Json targets;
    Json colors = Json::array();
    for (const auto& c : tg.colorTargets) colors.push_back(targetToJson(desc, c));
    targets["colorTargets"] = std::move(colors);
    targets["depthTarget"] = tg.depthTarget ? targetToJson(desc, *tg.depthTarget) : Json(nullptr);
    targets["clearColor"] = floats4(tg.clearColor);
    targets["clearDepth"] = optionalToJson(tg.clearDepth);
    targets["clearStencil"] = optionalToJson(tg.clearStencil);
    return targets;
}

Json vertexInputsToJson(const CompiledPass& cp) {
    Json inputs = Json::array();
    for (const auto& v : cp.vertexInputs)
        inputs.push_back(Json{{"semantic", v.semantic},
                              {"name", v.name},
                              {"type", typeName(v.type)},
                              {"location", v.location}});
    return inputs;
}

Json samplerBindingsToJson(const EffectDesc& desc, const CompiledPass& cp) {
    Json passSamplers = Json::array();
    for (const auto& b : cp.samplers) {
        Json bj;
        bj["sampler"] = b.sampler < desc.samplers.size() ? Json(desc.samplers[b.sampler].name) : Json(nullptr);
        bj["texture"] = indexName(desc, b.texture);
        bj["textureUnit"] = b.textureUnit;
        bj["kind"] = std::string(toString(b.kind));
        bj["glslName"] = b.glslName;
        passSamplers.push_back(std::move(bj));
    }
    return passSamplers;
}

Json parameterUseToJson(const EffectDesc& desc, const CompiledPass& cp) {
    Json used = Json::object();
    for (size_t i = 0; i < desc.parameters.size(); ++i)
        used[desc.parameters[i].name] = i < cp.parameterUsed.size() && cp.parameterUsed[i];
    return used;
}

Json compiledShadersToJson(const CompiledEffect& effect, const CompiledPass& cp) {
    Json stages = Json::array();
    for (uint32_t index : cp.shaders) {
        if (index >= effect.shaders.size()) continue;
        const CompiledShader& cs = effect.shaders[index];
        stages.push_back(Json{{"shader", index},
                              {"stage", std::string(toString(cs.stage))},
                              {"entry", cs.entryPoint},
                              {"profile", cs.profile},
                              {"spirvWords", cs.spirv.size()},
                              {"glslBytes", cs.glsl.size()}});
    }
    return stages;
}

// `cp` is null for a pass the compiler did not reach: its compiled parts are then empty.
Json passToJson(const CompiledEffect& effect, const PassDesc& p, const CompiledPass* cp) {
    const EffectDesc& desc = effect.desc;
    Json pj;
    pj["name"] = p.name;
    pj["runnable"] = cp ? cp->runnable : false;
    std::vector<Unsupported> reasons = p.unsupported;
    if (cp)
        for (const auto& r : cp->notRunnable) reasons.push_back(r);
    pj["reasons"] = reasonsToJson(reasons);
    pj["annotations"] = annotationsToJson(p.annotations);
    pj["draw"] = p.draw == PassDraw::Geometry ? "geometry" : p.draw == PassDraw::Buffer ? "buffer" : "nothing";
    pj["screenSpace"] = screenSpaceName(cp ? cp->screenSpace : CompiledPass::ScreenSpace::No);
    pj["shaders"] = shaderDescsToJson(p.shaders);
    // Only states the file set (the runtime resolves the rest to D3D9 defaults), spelled
    // as the model's own JSON writer spells them.
    pj["renderState"] = Json::parse(writeJsonRenderState(p.renderState));
    pj["targets"] = p.targets ? passTargetsToJson(desc, *p.targets) : Json(nullptr);  // null: the host's framebuffer
    if (cp) pj["compiledShaders"] = compiledShadersToJson(effect, *cp);
    pj["vertexInputs"] = cp ? vertexInputsToJson(*cp) : Json::array();
    pj["samplers"] = cp ? samplerBindingsToJson(desc, *cp) : Json::array();
    pj["parameterUsed"] = cp ? parameterUseToJson(desc, *cp) : Json::object();
    pj["location"] = locationToJson(p.location);
    return pj;
}

// `ct` is null for a technique the compiler did not reach.
Json techniqueToJson(const CompiledEffect& effect, const TechniqueDesc& t, const CompiledTechnique* ct) {
    Json tj;
    tj["name"] = t.name;
    tj["syntax"] = std::string(toString(t.syntax));
    tj["runnable"] = ct ? ct->runnable : false;
    tj["annotations"] = annotationsToJson(t.annotations);
    // The SAS technique Script's steps, resolved (empty: the passes run in order).
    Json script = Json::array();
    for (const auto& step : t.script) script.push_back(describeScriptStep(effect.desc, t, step));
    tj["script"] = std::move(script);
    Json passes = Json::array();
    for (size_t pi = 0; pi < t.passes.size(); ++pi) {
        const CompiledPass* cp = ct && pi < ct->passes.size() ? &ct->passes[pi] : nullptr;
        passes.push_back(passToJson(effect, t.passes[pi], cp));
    }
    tj["passes"] = std::move(passes);
    return tj;
}

Json sasToJson(const EffectDesc& desc) {
    if (!desc.sas) return nullptr;
    const SasGlobal& sas = *desc.sas;
    auto className = [](ScriptClass c) {
        return c == ScriptClass::Object ? "object" : c == ScriptClass::Scene ? "scene" : "sceneorobject";
    };
    auto orderName = [](ScriptOrder o) {
        return o == ScriptOrder::Standard ? "standard" : o == ScriptOrder::PreProcess ? "preprocess" : "postprocess";
    };
    return Json{{"scriptClass", className(sas.scriptClass)},
                {"scriptOrder", orderName(sas.scriptOrder)},
                {"technique", sas.technique < desc.techniques.size() ? Json(desc.techniques[sas.technique].name)
                                                                     : Json(nullptr)}};
}

Json blockToJson(const EffectDesc& desc, const ParameterBlockLayout& b) {
    Json bj;
    bj["name"] = b.name;
    bj["glslName"] = b.glslName;
    bj["binding"] = b.binding;
    bj["size"] = b.size;
    Json members = Json::array();
    for (const auto& m : b.members) {
        Json mj;
        mj["name"] = m.name;
        mj["parameter"] = m.parameter < desc.parameters.size() ? Json(desc.parameters[m.parameter].name) : Json(nullptr);
        mj["type"] = typeName(m.type);
        mj["offset"] = m.offset;
        mj["size"] = m.size;
        mj["arrayStride"] = m.arrayStride;
        mj["matrixStride"] = m.matrixStride;
        mj["rowMajor"] = m.rowMajor;
        members.push_back(std::move(mj));
    }
    bj["members"] = std::move(members);
    return bj;
}

}  // namespace

Json reflectionToJson(const CompiledEffect& effect) {
    const EffectDesc& desc = effect.desc;
    Json root;
    root["file"] = desc.path;
    root["annotations"] = annotationsToJson(desc.annotations);

    const std::vector<std::vector<std::string>> usedBy = passesUsingEachParameter(effect);
    Json parameters = Json::array();
    for (size_t i = 0; i < desc.parameters.size(); ++i)
        parameters.push_back(parameterToJson(desc.parameters[i], usedBy[i]));
    root["parameters"] = std::move(parameters);

    Json textures = Json::array();
    for (const auto& t : desc.textures) textures.push_back(textureToJson(t));
    root["textures"] = std::move(textures);

    Json samplers = Json::array();
    for (const auto& s : desc.samplers) samplers.push_back(samplerToJson(desc, s));
    root["samplers"] = std::move(samplers);

    Json techniques = Json::array();
    for (size_t ti = 0; ti < desc.techniques.size(); ++ti) {
        const CompiledTechnique* ct = ti < effect.techniques.size() ? &effect.techniques[ti] : nullptr;
        techniques.push_back(techniqueToJson(effect, desc.techniques[ti], ct));
    }
    root["techniques"] = std::move(techniques);
    root["sas"] = sasToJson(desc);

    Json blocks = Json::array();
    for (const auto& b : effect.blocks) blocks.push_back(blockToJson(desc, b));
    root["blocks"] = std::move(blocks);
    return root;
}

}  // namespace fxrt::cli
