// compileEffect: plan (bindings, wrappers) -> per pass, stage by stage: cache or glslang +
// SPIRV-Cross -> assemble passes and effect-wide blocks.
#include "fxrt/compile/compiler.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include "fxrt/compile/hlsl_frontend.h"
#include "fxrt/model/host_semantics.h"
#include "fxrt/model/shader_profile.h"
#include "fxrt/compile/hlsl_scan.h"
#include "fxrt/compile/shader_cache.h"
#include "fxrt/compile/source_lines.h"
#include "fxrt/compile/spirv_backend.h"

#ifndef FXRT_VERSION
#define FXRT_VERSION "0"
#endif

namespace fxrt {
namespace {

using detail::InterfaceVariable;
using detail::ShaderArtifact;

std::string_view stageNoun(ShaderStage s) {
    switch (s) {
        case ShaderStage::Vertex: return "vertex";
        case ShaderStage::Pixel: return "pixel";
        case ShaderStage::Geometry: return "geometry";
        case ShaderStage::Hull: return "hull";
        case ShaderStage::Domain: return "domain";
        case ShaderStage::Compute: return "compute";
    }
    return "?";
}

std::string_view declaration(TextureKind kind) {
    switch (kind) {
        case TextureKind::Texture1D: return "sampler1D";
        case TextureKind::Texture3D: return "sampler3D";
        case TextureKind::TextureCube: return "samplerCUBE";
        default: return "sampler2D";
    }
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + ",";
    return s;
}

// A shader of a pass after validation: what glslang compiles.
struct StageJob {
    const ShaderDesc* desc = nullptr;
    ShaderProfile profile;
    std::string glslangEntry;  // the function itself or its generated wrapper
};

struct PassPlan {
    bool runnable = true;
    std::vector<Unsupported> notRunnable;
    std::vector<StageJob> stages;  // pipeline order
};

constexpr ShaderStage kPipelineOrder[] = {ShaderStage::Vertex, ShaderStage::Hull, ShaderStage::Domain,
                                          ShaderStage::Geometry, ShaderStage::Pixel};

class EffectCompiler {
public:
    EffectCompiler(const EffectDesc& desc, const CompileOptions& options, CompileResult& result)
        : m_desc(desc), m_options(options), m_result(result), m_cache(options.cacheDir) {}
    // The model is moved into the compiled effect at the end instead of copied.
    EffectCompiler(EffectDesc&& desc, const CompileOptions& options, CompileResult& result)
        : EffectCompiler(static_cast<const EffectDesc&>(desc), options, result) {
        m_movableDesc = &desc;
    }

    void run();

private:
    void planBindings();
    void planPasses();
    void planPass(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass);
    std::optional<StageJob> planStage(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass, ShaderStage stage,
                                      const ShaderDesc& s, bool& shaderError);
    bool checkProfile(const ShaderDesc& s, ShaderStage stage);
    const detail::HlslFunction* entryFunction(const ShaderDesc& s, size_t& overloads);
    bool checkUniformArguments(const ShaderDesc& s, const detail::HlslFunction& fn);
    std::string geometryShaderProblem(const ShaderDesc& s, const detail::HlslFunction& fn) const;
    void addFixedFunctionStandIns(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass);
    void checkPipelineShape(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass);
    std::string buildUnit();
    // The unit glslang compiles for one entry point: functions it cannot reach blanked out.
    const std::string& unitFor(const std::string& entryPoint);
    std::string wrapperFor(const ShaderDesc& shader, const detail::HlslFunction& fn);
    void notRunnable(PassPlan& plan, const TechniqueDesc& t, SourceLocation where, std::string reason);
    std::optional<uint32_t> compileStage(const PassDesc& pass, const PassPlan& plan, size_t stageIndex,
                                         std::string& identity, const ShaderArtifact*& artifact);
    void assemble(CompiledPass& out, const PassDesc& pass, const std::vector<uint32_t>& artifacts);
    CompiledPass::ScreenSpace screenSpaceOf(const CompiledPass& pass) const;
    bool readsPixelPosition(const std::string& entry) const;
    uint32_t inputPatchSize(const std::string& hullEntry) const;
    std::vector<bool> wantedTechniques();  // per technique: compile it (CompileOptions::techniques)
    const detail::FrontendResult& frontend(const StageJob& job);

    const EffectDesc& m_desc;
    EffectDesc* m_movableDesc = nullptr;  // m_desc, when the caller gave it up
    const CompileOptions& m_options;
    CompileResult& m_result;
    detail::ShaderCache m_cache;
    Diagnostics& diags() { return m_result.diagnostics; }

    detail::HlslScan m_scan;
    detail::BindingPlan m_plan;
    std::string m_mainFile;
    std::string m_wrappers;
    std::map<std::string, std::string> m_wrapperNames;  // entry + args -> wrapper function
    std::vector<std::vector<PassPlan>> m_passPlans;     // [technique][pass]
    bool m_cancelled = false;  // CompileOptions::cancel was seen
    std::string m_code;  // the effect's HLSL as glslang gets it (hlsl_scan.h: withoutUniformParameterQualifiers)
    std::vector<detail::DeferredInitializer> m_deferred;  // run by every entry wrapper first
    std::string m_prologue;                               // ... as HLSL lines
    std::string m_unit;
    std::string m_unitHeader;  // sampler declarations and the #line that starts the effect's text
    std::map<std::string, std::string> m_prunedUnits;  // entry point -> unitFor()
    std::unique_ptr<detail::SourceLines> m_lines;
    std::string m_effectKey;

    std::map<std::string, std::unique_ptr<detail::FrontendResult>> m_front;  // glslang once per entry
    std::map<std::string, uint32_t> m_shaderByIdentity;                       // final shader dedupe
    std::deque<ShaderArtifact> m_artifacts;  // parallel to effect.shaders; deque: producers are referenced while growing
    std::set<std::string> m_failedIdentities;
    // Vertex shaders fxrt writes for D3D9 passes that have only a pixel shader; deque: plans
    // point into it.
    std::deque<ShaderDesc> m_standInShaders;
    bool m_standInWritten = false, m_standInPixelWritten = false;
    const ShaderDesc* standInVertexShader(const PassDesc& pass, const ShaderDesc& pixel);
    const ShaderDesc* standInPixelShader(const PassDesc& pass, const ShaderDesc& vertex);
};

// D3D9 draws a pass without a vertex shader with fixed-function vertex processing: SpriteBatch
// (XNA/MonoGame custom sprite effects are pixel shaders only) and the DXSDK's post-processing
// quads send pretransformed positions, a vertex colour and texture coordinates. Such a pass
// gets this stand-in, which passes the host's quad through (clip-space position, white, its
// UV), so the host draws it a full-screen quad (CompiledPass::ScreenSpace::ClipSpace) over the
// scene input, as a sprite over the whole target. The application's quad can carry more
// texture coordinate sets than the one (the DXSDK DepthOfField's pixel shader reads jittered
// UVs in TEXCOORD1..5): the host's quad has its UV in all of D3D9's eight sets.
constexpr const char* kStandInVertexEntry = "fxrtFixedFunctionVS";
constexpr int kFixedFunctionTexcoordSets = 8;

const ShaderDesc* EffectCompiler::standInVertexShader(const PassDesc& pass, const ShaderDesc& pixel) {
    if (!m_standInWritten) {
        std::string members, copies;
        for (int set = 0; set < kFixedFunctionTexcoordSets; ++set) {
            members += " float2 uv" + std::to_string(set) + " : TEXCOORD" + std::to_string(set) + ";";
            copies += " o.uv" + std::to_string(set) + " = uv;";
        }
        m_wrappers += "struct FxrtFixedFunctionVertex { float4 position : POSITION; float4 color : COLOR0;" + members +
                      " };\n"
                      "FxrtFixedFunctionVertex fxrtFixedFunctionVS(float4 position : POSITION, float2 uv : TEXCOORD0) {\n"
                      "  FxrtFixedFunctionVertex o; o.position = position; o.color = float4(1, 1, 1, 1);" +
                      copies + "\n  return o; }\n";
        m_standInWritten = true;
    }
    ShaderDesc& vs = m_standInShaders.emplace_back();
    vs.stage = ShaderStage::Vertex;
    vs.entryPoint = kStandInVertexEntry;
    // The pixel shader's model (ps_2_0 -> vs_2_0, ps_4_0_level_9_1 -> vs_4_0_level_9_1).
    vs.profile = "vs" + pixel.profile.substr(std::min<size_t>(2, pixel.profile.size()));
    vs.resolvedProfile = parseShaderProfile(vs.profile);
    vs.location = pass.location;
    return &vs;
}

// D3D9 draws a pass without a pixel shader with its fixed-function texture stages. With the
// stages at their defaults (the parser leaves a pass that sets any of them not runnable) and no
// texture set on them, stage 0 passes the interpolated diffuse colour through: this stand-in
// returns the vertex shader's COLOR0, white where it writes none (D3D9's default diffuse).
constexpr const char* kStandInPixelEntry = "fxrtFixedFunctionPS";

const ShaderDesc* EffectCompiler::standInPixelShader(const PassDesc& pass, const ShaderDesc& vertex) {
    if (!m_standInPixelWritten) {
        m_wrappers += "float4 fxrtFixedFunctionPS(float4 diffuse : COLOR0) : COLOR0 { return diffuse; }\n";
        m_standInPixelWritten = true;
    }
    ShaderDesc& ps = m_standInShaders.emplace_back();
    ps.stage = ShaderStage::Pixel;
    ps.entryPoint = kStandInPixelEntry;
    // The vertex shader's model, at least 2_0 (vs_1_1 has no pixel counterpart glslang takes).
    const std::optional<ShaderProfile> model = vertex.resolvedProfile;
    ps.profile = model && model->major >= 2 ? "ps" + vertex.profile.substr(std::min<size_t>(2, vertex.profile.size())) : "ps_2_0";
    ps.resolvedProfile = parseShaderProfile(ps.profile);
    ps.location = pass.location;
    return &ps;
}

void EffectCompiler::planBindings() {
    m_plan.blockBindings["$Global"] = 0;
    uint32_t binding = 1;
    auto addBlock = [&](const std::string& name) {
        if (!name.empty() && m_plan.blockBindings.emplace(name, binding).second) ++binding;
    };
    for (const auto& cb : m_scan.cbuffers) addBlock(cb);
    for (const auto& p : m_desc.parameters) addBlock(p.constantBuffer);
    m_plan.nextFreeBinding = binding;

    uint32_t unit = 0;
    for (const auto& s : m_desc.samplers)
        if (!s.d3d10SamplerState) m_plan.samplerUnits.emplace(s.name, unit++);
    for (const auto& pair : m_scan.samplePairs)
        if (!m_plan.samplerUnits.count(pair.first) && m_plan.pairUnits.emplace(pair, unit).second) ++unit;
    m_plan.nextFreeUnit = unit;
}

std::string EffectCompiler::wrapperFor(const ShaderDesc& shader, const detail::HlslFunction& fn) {
    std::string key = fn.name + "(" + joined(shader.uniformArguments) + ")" + std::to_string(fn.parameters.size());
    for (const auto& p : fn.parameters) key += "\n" + p.text;
    if (auto it = m_wrapperNames.find(key); it != m_wrapperNames.end()) return it->second;
    std::string name = "fxrtEntry_" + fn.name + "_" + std::to_string(m_wrapperNames.size());
    std::string params, args;
    size_t uniformIndex = 0;
    for (const auto& p : fn.parameters) {
        if (!args.empty()) args += ", ";
        if (p.isUniform) {
            if (uniformIndex < shader.uniformArguments.size()) args += shader.uniformArguments[uniformIndex];
            else args += p.defaultValue;
            ++uniformIndex;
        } else {
            if (!params.empty()) params += ", ";
            params += p.text;
            args += p.name;
        }
    }
    // Each wrapper is compiled only for its own entry point (a bad argument in one pass must not
    // break the others); its lines map to the pass that asked for it.
    m_wrappers += "#ifdef FXRT_WRAPPER_" + name + "\n";
    std::string lineDirective = "#line " + std::to_string(shader.location.line ? shader.location.line : 1) + " \"" +
                                (shader.location.file.empty() ? m_mainFile : shader.location.file) + "\"\n";
    m_wrappers += lineDirective;
    m_wrappers += fn.attributes + (fn.attributes.empty() ? "" : " ") + fn.returnType + " " + name + "(" + params + ")" +
                  (fn.semantic.empty() ? "" : " : " + fn.semantic) + " {\n" + m_prologue + lineDirective +
                  (fn.returnType == "void" ? "" : " return") + "\n";
    // The call sits where the pass wrote it (entry name at the shader's column), so a message
    // about an argument points into the pass's `compile` statement.
    m_wrappers += lineDirective;
    m_wrappers += std::string(shader.location.column > 1 ? shader.location.column - 1 : 0, ' ') + fn.name + "(" + args + "); }\n";
    m_wrappers += "#endif\n";
    m_wrapperNames.emplace(key, name);
    return name;
}

void EffectCompiler::notRunnable(PassPlan& plan, const TechniqueDesc& t, SourceLocation where, std::string reason) {
    // One diagnostic per pass (its first reason); every reason is kept in the reflection.
    if (plan.notRunnable.empty()) {
        std::string message = "technique '" + t.name + "' cannot run on OpenGL: " + reason;
        if (m_options.strict) diags().error(where, message);
        else diags().warning(where, message);
    }
    plan.runnable = false;
    plan.notRunnable.push_back({std::move(where), std::move(reason)});
}

void EffectCompiler::planPasses() {
    for (const auto& t : m_desc.techniques) {
        auto& plans = m_passPlans.emplace_back();
        for (const auto& pass : t.passes) planPass(plans.emplace_back(), t, pass);
    }
}

void EffectCompiler::planPass(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass) {
    for (const auto& u : pass.unsupported) notRunnable(plan, t, u.location, u.reason);
    // The parser already knows this pass cannot run (its shaders may be incomplete, e.g.
    // chosen from a shader array at run time): nothing more to check or compile.
    if (!pass.unsupported.empty()) return;
    bool shaderError = false;
    for (ShaderStage stage : kPipelineOrder) {
        const ShaderDesc* s = pass.shader(stage);
        if (!s || s->kind == ShaderSourceKind::Null) continue;
        if (std::optional<StageJob> job = planStage(plan, t, pass, stage, *s, shaderError)) plan.stages.push_back(*job);
    }
    if (shaderError) {
        plan.runnable = false;
        plan.notRunnable.push_back({pass.location, "a shader of pass '" + pass.name + "' is invalid"});
        return;
    }
    addFixedFunctionStandIns(plan, t, pass);
    checkPipelineShape(plan, t, pass);
}

// What glslang compiles for one shader of a pass; nullopt when the shader is invalid (an
// error, and `shaderError` set) or the pass cannot run with it (notRunnable).
std::optional<StageJob> EffectCompiler::planStage(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass,
                                                  ShaderStage stage, const ShaderDesc& s, bool& shaderError) {
    if (s.kind == ShaderSourceKind::Asm) {
        notRunnable(plan, t, s.location,
                    std::string("pass '") + pass.name + "' uses an assembly " + std::string(stageNoun(stage)) + " shader");
        return std::nullopt;
    }
    size_t overloads = 0;
    const detail::HlslFunction* fn = checkProfile(s, stage) ? entryFunction(s, overloads) : nullptr;
    if (!fn || !checkUniformArguments(s, *fn)) {
        shaderError = true;
        return std::nullopt;
    }
    if (stage == ShaderStage::Geometry) {
        if (std::string reason = geometryShaderProblem(s, *fn); !reason.empty()) {
            notRunnable(plan, t, s.location, std::move(reason));
            return std::nullopt;
        }
    }
    StageJob job;
    job.desc = &s;
    job.profile = *s.resolvedProfile;
    // An SM4+ pass of an effect written with D3D9 samplers (tex2D on sampler_state samplers,
    // no D3D10 texture objects: FX Composer's technique10s) needs glslang's D3D9 sampler
    // semantics too.
    if (!job.profile.dx9 && !m_scan.samplerUses.empty() && m_scan.samplePairs.empty()) job.profile.dx9 = true;
    // An overloaded entry point is called from a wrapper: glslang picks an entry point by name
    // alone, a call by its argument types.
    const bool hasUniforms = std::any_of(fn->parameters.begin(), fn->parameters.end(), [](const auto& p) { return p.isUniform; });
    job.glslangEntry = hasUniforms || overloads > 1 || !m_deferred.empty() ? wrapperFor(s, *fn) : fn->name;
    return job;
}

// The profile is known (read by the front end) and of the stage it is compiled for.
bool EffectCompiler::checkProfile(const ShaderDesc& s, ShaderStage stage) {
    const std::optional<ShaderProfile>& profile = s.resolvedProfile;
    if (!profile) {
        std::string hint = closestMatch(s.profile, knownShaderProfiles());
        diags().error(s.location,
                      "unknown shader profile '" + s.profile + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
        return false;
    }
    if (profile->stage != stage) {
        diags().error(s.location, "profile '" + s.profile + "' is not a " + std::string(stageNoun(stage)) + " shader profile");
        return false;
    }
    return true;
}

// HLSL overloads entry points: the overload whose uniform parameters fit the arguments the
// pass gives (fxc does the same). `overloads` counts the functions of that name.
const detail::HlslFunction* EffectCompiler::entryFunction(const ShaderDesc& s, size_t& overloads) {
    auto fits = [&](const detail::HlslFunction& f) {
        size_t all = 0, required = 0;
        for (const auto& p : f.parameters)
            if (p.isUniform) ++all, required += p.defaultValue.empty() ? 1 : 0;
        return s.uniformArguments.size() <= all && s.uniformArguments.size() >= required;
    };
    const detail::HlslFunction* fn = nullptr;
    for (const auto& candidate : m_scan.functions) {
        if (candidate.name != s.entryPoint) continue;
        ++overloads;
        if (!fn || (!fits(*fn) && fits(candidate))) fn = &candidate;
    }
    if (!fn) {
        std::vector<std::string_view> functionNames;
        for (const auto& f : m_scan.functions) functionNames.push_back(f.name);
        std::string hint = closestMatch(s.entryPoint, functionNames);
        diags().error(s.location, "entry point '" + s.entryPoint + "' is not a function of the effect" +
                                      (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    return fn;
}

bool EffectCompiler::checkUniformArguments(const ShaderDesc& s, const detail::HlslFunction& fn) {
    size_t uniforms = std::count_if(fn.parameters.begin(), fn.parameters.end(), [](const auto& p) { return p.isUniform; });
    size_t withoutDefault = std::count_if(fn.parameters.begin(), fn.parameters.end(),
                                          [](const auto& p) { return p.isUniform && p.defaultValue.empty(); });
    if (s.uniformArguments.size() <= uniforms && s.uniformArguments.size() >= withoutDefault) return true;
    diags().error(s.location, "'" + s.entryPoint + "' has " + std::to_string(uniforms) +
                                  " uniform parameter(s) but the pass passes " + std::to_string(s.uniformArguments.size()));
    return false;
}

// Why glslang cannot compile this geometry shader ("" when it can).
std::string EffectCompiler::geometryShaderProblem(const ShaderDesc& s, const detail::HlslFunction& fn) const {
    std::string bad;
    for (const auto& param : fn.parameters) {
        std::string compact;
        for (char c : param.text)
            if (!std::isspace(static_cast<unsigned char>(c))) compact += c;
        for (const auto& st : m_scan.structsWithArrays)
            if (compact.find("Stream<" + st + ">") != std::string::npos) bad = st;
    }
    if (!bad.empty())
        return "geometry shader '" + s.entryPoint + "' streams struct '" + bad +
               "', which has an array member (glslang cannot compile that)";
    // An input primitive of a struct with clip distances: glslang crashes.
    for (const auto& param : fn.parameters) {
        if (param.text.find("Stream") != std::string::npos) continue;
        for (const auto& st : m_scan.structsWithClipDistances) {
            const size_t at = param.text.find(st);
            const bool word = at != std::string::npos &&
                              (at == 0 || !std::isalnum(static_cast<unsigned char>(param.text[at - 1]))) &&
                              (at + st.size() == param.text.size() ||
                               !std::isalnum(static_cast<unsigned char>(param.text[at + st.size()])));
            if (word) bad = st;
        }
    }
    if (!bad.empty())
        return "geometry shader '" + s.entryPoint + "' reads struct '" + bad +
               "' with SV_ClipDistance/SV_CullDistance as its input (glslang 12 crashes compiling that)";
    return {};
}

// A stand-in's job, with the D3D9 sampler semantics of the pass's own shader beside it;
// nullopt when its profile did not resolve.
std::optional<StageJob> standInJob(const ShaderDesc* desc, const char* entry, bool dx9) {
    const std::optional<ShaderProfile>& profile = desc->resolvedProfile;
    if (!profile) return std::nullopt;
    StageJob job;
    job.desc = desc;
    job.profile = *profile;
    job.profile.dx9 = dx9;
    job.glslangEntry = entry;
    return job;
}

// A D3D9 pass with only a pixel shader gets the fixed-function vertex stand-in before it, one
// with only a vertex shader the texture-stage stand-in after it.
void EffectCompiler::addFixedFunctionStandIns(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass) {
    const ShaderDesc* pixel = pass.shader(ShaderStage::Pixel);
    const ShaderDesc* vertex = pass.shader(ShaderStage::Vertex);
    const bool fixedFunctionVertices = t.syntax == TechniqueSyntax::D3D9 && pixel && pixel->kind == ShaderSourceKind::Hlsl &&
                                       !plan.stages.empty() && (!vertex || vertex->kind == ShaderSourceKind::Null);
    if (fixedFunctionVertices) {
        const ShaderDesc* desc = standInVertexShader(pass, *pixel);
        if (auto job = standInJob(desc, kStandInVertexEntry, plan.stages.front().profile.dx9))
            plan.stages.insert(plan.stages.begin(), *job);
    }
    const bool fixedFunctionPixels = t.syntax == TechniqueSyntax::D3D9 && vertex && vertex->kind == ShaderSourceKind::Hlsl &&
                                     !plan.stages.empty() && (!pixel || pixel->kind == ShaderSourceKind::Null) &&
                                     !pass.shader(ShaderStage::Geometry) && !pass.shader(ShaderStage::Hull);
    if (fixedFunctionPixels) {
        const ShaderDesc* desc = standInPixelShader(pass, *vertex);
        if (auto job = standInJob(desc, kStandInPixelEntry, plan.stages.back().profile.dx9)) plan.stages.push_back(*job);
    }
}

// Stages GL cannot draw without: a compute shader in a pass, a missing vertex or pixel shader
// (with no stand-in for it), half of a tessellation pair.
void EffectCompiler::checkPipelineShape(PassPlan& plan, const TechniqueDesc& t, const PassDesc& pass) {
    if (const ShaderDesc* cs = pass.shader(ShaderStage::Compute); cs && cs->kind != ShaderSourceKind::Null)
        notRunnable(plan, t, cs->location, "pass '" + pass.name + "' sets a compute shader");
    auto has = [&](ShaderStage st) {
        const ShaderDesc* s = pass.shader(st);
        return s && s->kind == ShaderSourceKind::Hlsl;
    };
    auto missing = [&](ShaderStage st) { return !pass.shader(st) || pass.shader(st)->kind == ShaderSourceKind::Null; };
    if (missing(ShaderStage::Vertex) && missing(ShaderStage::Pixel))
        notRunnable(plan, t, pass.location, "pass '" + pass.name + "' has no vertex or pixel shader (fixed-function pipeline)");
    else if (missing(ShaderStage::Vertex) && (plan.stages.empty() || plan.stages.front().desc->stage != ShaderStage::Vertex))
        notRunnable(plan, t, pass.location, "pass '" + pass.name + "' has no vertex shader (fixed-function vertex processing)");
    else if (missing(ShaderStage::Pixel) && (plan.stages.empty() || plan.stages.back().desc->stage != ShaderStage::Pixel))
        notRunnable(plan, t, pass.location,
                    "pass '" + pass.name + "' has no pixel shader (" +
                        (t.syntax == TechniqueSyntax::D3D9 ? "fixed-function texture stages" : "a depth-only pass") + ")");
    if (has(ShaderStage::Hull) != has(ShaderStage::Domain))
        notRunnable(plan, t, pass.location, "pass '" + pass.name + "' needs both a hull and a domain shader");
}

std::string EffectCompiler::buildUnit() {
    std::string unit = "// fxrt: D3D9 sampler declarations (the effect declares them with sampler_state)\n";
    for (const auto& s : m_desc.samplers) {
        if (s.d3d10SamplerState) continue;
        // Declared with D3D9's `sampler` keyword but passed to Texture.Sample() (XNA's SM4
        // macros): a D3D10 sampler state.
        if (std::any_of(m_scan.samplePairs.begin(), m_scan.samplePairs.end(),
                        [&](const auto& pair) { return pair.second == s.name; })) {
            unit += "SamplerState " + s.name + ";\n";
            continue;
        }
        // A `sampler` of no type is what the intrinsic sampling it makes it (tex2D, texCUBE), as
        // fxc compiles it; the texture's type annotation only tells the loader what to load.
        const TextureKind used = m_scan.usedKind(s.name);
        const TextureDesc* texture = s.texture < m_desc.textures.size() ? &m_desc.textures[s.texture] : nullptr;
        TextureKind kind = s.kindFromTexture ? TextureKind::Unspecified : s.kind;
        if (kind == TextureKind::Unspecified) kind = used;
        if (kind == TextureKind::Unspecified && texture) kind = texture->kind;
        if (s.kindFromTexture && texture && kind != texture->kind)
            diags().warning(s.location, "sampler '" + s.name + "' samples texture '" + texture->name + "' as " +
                                            std::string(toString(kind)) + ", but the texture is declared " +
                                            std::string(toString(texture->kind)) +
                                            ": a texture of that type reads as black through it");
        unit += std::string(declaration(kind)) + " " + s.name + ";\n";
    }
    unit += "#line 1 \"" + m_mainFile + "\"\n";
    m_unitHeader = unit;
    unit += m_code;
    unit += "\n";
    unit += m_wrappers;
    return unit;
}

const std::string& EffectCompiler::unitFor(const std::string& entryPoint) {
    auto& slot = m_prunedUnits[entryPoint];
    if (slot.empty()) slot = m_unitHeader + detail::keepReachable(m_code, m_scan, entryPoint) + "\n" + m_wrappers;
    return slot;
}

const detail::FrontendResult& EffectCompiler::frontend(const StageJob& job) {
    std::string key = std::string(toString(job.desc->stage)) + "|" + job.glslangEntry + "|" + (job.profile.dx9 ? "dx9" : "d3d10");
    auto& slot = m_front[key];
    if (!slot) {
        detail::FrontendRequest request;
        request.source = unitFor(job.desc->entryPoint);
        request.wholeUnit = m_unit;
        request.stage = job.desc->stage;
        request.entryPoint = job.glslangEntry;
        request.dx9Compatible = job.profile.dx9;
        if (job.glslangEntry != job.desc->entryPoint) request.preamble = "#define FXRT_WRAPPER_" + job.glslangEntry + "\n";
        request.cancel = m_options.cancel;
        slot = std::make_unique<detail::FrontendResult>(detail::defaultHlslFrontend().compile(request, *m_lines, job.desc->location));
    }
    return *slot;
}

std::optional<uint32_t> EffectCompiler::compileStage(const PassDesc& pass, const PassPlan& plan, size_t index,
                                                     std::string& identity, const ShaderArtifact*& producer) {
    const StageJob& job = plan.stages[index];
    const ShaderDesc& s = *job.desc;
    ShaderStage stage = s.stage;
    bool feedsRasterizer = true;
    for (size_t k = index + 1; k < plan.stages.size(); ++k)
        if (plan.stages[k].desc->stage != ShaderStage::Pixel) feedsRasterizer = false;
    if (stage == ShaderStage::Pixel || stage == ShaderStage::Hull) feedsRasterizer = false;

    std::optional<detail::AlphaTest> alpha;
    if (stage == ShaderStage::Pixel && pass.renderState.alphaTestEnable.value_or(false)) {
        alpha = detail::AlphaTest{pass.renderState.alphaFunc.value_or(CompareFunc::Always), pass.renderState.alphaRef.value_or(0.0f)};
        if (alpha->func == CompareFunc::Always) alpha.reset();
    }
    // Identity: what makes this shader's output differ. A consumer's locations come from its
    // producer, so the producer's output interface is part of it; the alpha test is baked into GLSL.
    std::string id = std::string(toString(stage)) + "|" + s.entryPoint + "|" + s.profile + "|" + joined(s.uniformArguments) +
                     "|raster=" + (feedsRasterizer ? "1" : "0");
    // A consumer depends on its producer only through the producer's output interface.
    if (stage != ShaderStage::Vertex) {
        id += "|from{";
        if (producer)
            for (const auto& o : producer->outputs)
                id += o.semantic + ":" + std::to_string(o.location) + ":" + std::to_string(o.locationCount) + ":" +
                      std::string(toString(o.type.base)) + std::to_string(o.type.columns) + ",";
        id += "}";
    }
    if (alpha) id += "|alpha=" + std::string(toString(alpha->func)) + ":" + std::to_string(alpha->ref);
    identity = id;

    if (auto it = m_shaderByIdentity.find(id); it != m_shaderByIdentity.end()) {
        producer = &m_artifacts[it->second];
        return it->second;
    }
    if (m_failedIdentities.count(id)) return std::nullopt;

    // The key: the options and binding plan, what this shader can reach in the source, its identity.
    std::string cacheKey;
    std::optional<ShaderArtifact> artifact;
    // The cached entry must describe this very shader; anything else is a collision or corruption.
    auto describesThis = [&](const std::optional<ShaderArtifact>& a) {
        return a && a->shader.stage == stage && a->shader.entryPoint == s.entryPoint;
    };
    if (m_options.memoryCache || m_cache.enabled())
        cacheKey = detail::ContentHash().add(m_effectKey).add(unitFor(s.entryPoint)).add(id).hex();
    if (m_options.memoryCache) {
        artifact = detail::memoryCacheLoad(*m_options.memoryCache, cacheKey);
        if (!describesThis(artifact)) artifact.reset();
        if (artifact) ++m_result.stats.shadersFromMemory;
    }
    if (!artifact && m_cache.enabled()) {
        artifact = m_cache.load(cacheKey);
        if (!describesThis(artifact)) artifact.reset();
        if (artifact) {
            ++m_result.stats.shadersFromCache;
            if (m_options.memoryCache) detail::memoryCacheStore(*m_options.memoryCache, cacheKey, *artifact);
        }
    }
    if (!artifact) {
        const detail::FrontendResult& front = frontend(job);
        if (!front.ok) {
            diags().append(front.diagnostics);
            m_failedIdentities.insert(id);
            return std::nullopt;
        }
        ShaderArtifact a;
        for (const auto& d : front.diagnostics.items()) a.diagnostics.push_back(d);
        detail::BackendRequest request;
        request.stage = stage;
        request.spirv = &front.spirv;
        request.feedsRasterizer = feedsRasterizer;
        request.producerOutputs = producer ? &producer->outputs : nullptr;
        request.plan = &m_plan;
        request.alphaTest = alpha;
        request.defaultUnwrittenInputs = s.entryPoint == kStandInPixelEntry;
        Diagnostics backendDiags;
        bool ok = detail::runSpirvBackend(request, a, backendDiags, s.location);
        for (const auto& d : backendDiags.items()) a.diagnostics.push_back(d);
        if (!ok) {
            diags().append(backendDiags);
            m_failedIdentities.insert(id);
            return std::nullopt;
        }
        a.shader.entryPoint = s.entryPoint;
        a.shader.profile = s.profile;
        a.shader.glslangEntryPoint = job.glslangEntry;
        ++m_result.stats.shadersCompiled;
        if (m_cache.enabled()) m_cache.store(cacheKey, a);
        if (m_options.memoryCache) detail::memoryCacheStore(*m_options.memoryCache, cacheKey, a);
        artifact = std::move(a);
    }
    for (const auto& d : artifact->diagnostics) diags().add(d);
    if (!artifact->missingInputs.empty()) {
        const ShaderDesc* from = index > 0 ? plan.stages[index - 1].desc : nullptr;
        for (const auto& sem : artifact->missingInputs)
            diags().error(pass.location, std::string(stageNoun(stage)) + " shader input '" + sem + "' of '" + s.entryPoint +
                                             "' is not written by the " +
                                             (from ? std::string(stageNoun(from->stage)) + " shader '" + from->entryPoint + "'"
                                                   : std::string("previous stage")));
        m_failedIdentities.insert(id);
        return std::nullopt;
    }
    uint32_t shaderIndex = static_cast<uint32_t>(m_artifacts.size());
    m_artifacts.push_back(std::move(*artifact));
    m_shaderByIdentity.emplace(id, shaderIndex);
    producer = &m_artifacts.back();
    return shaderIndex;
}

std::vector<bool> EffectCompiler::wantedTechniques() {
    std::vector<bool> wanted(m_desc.techniques.size(), m_options.techniques.empty());
    std::vector<std::string_view> names;
    for (const auto& t : m_desc.techniques) names.push_back(t.name);
    for (const std::string& name : m_options.techniques) {
        auto it = std::find(names.begin(), names.end(), name);
        if (it != names.end()) {
            wanted[size_t(it - names.begin())] = true;
            continue;
        }
        std::string hint = closestMatch(name, names);
        SourceLocation where;
        where.file = m_mainFile;
        diags().error(where, "technique '" + name + "' is not in the effect" +
                                 (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    return wanted;
}

constexpr uint32_t kBuiltInLayer = 9, kBuiltInViewportIndex = 10;  // SPIR-V BuiltIn values

// Whether SPIR-V module `words` decorates a variable or a block member as built-in `builtIn`.
bool declaresBuiltIn(const std::vector<uint32_t>& words, uint32_t builtIn) {
    constexpr uint32_t kOpDecorate = 71, kOpMemberDecorate = 72, kDecorationBuiltIn = 11;
    constexpr size_t kHeaderWords = 5;
    for (size_t i = kHeaderWords; i < words.size();) {
        const uint32_t count = words[i] >> 16, op = words[i] & 0xFFFF;
        if (count == 0 || i + count > words.size()) break;
        if (op == kOpDecorate && count >= 4 && words[i + 2] == kDecorationBuiltIn && words[i + 3] == builtIn) return true;
        if (op == kOpMemberDecorate && count >= 5 && words[i + 3] == kDecorationBuiltIn && words[i + 4] == builtIn)
            return true;
        i += count;
    }
    return false;
}

void EffectCompiler::assemble(CompiledPass& out, const PassDesc& pass, const std::vector<uint32_t>& shaders) {
    out.shaders = shaders;
    out.parameterUsed.assign(m_desc.parameters.size(), false);
    std::set<uint32_t> units;
    for (uint32_t index : shaders) {
        const ShaderArtifact& a = m_artifacts[index];
        if (a.shader.stage == ShaderStage::Vertex) {
            for (const auto& in : a.inputs) out.vertexInputs.push_back({in.semantic, in.name, in.type, in.location});
        }
        for (const auto& member : a.usedMembers) {
            uint32_t p = m_desc.findParameter(member);
            if (p != kNoIndex) out.parameterUsed[p] = true;
        }
        for (size_t k = 0; k < a.samplers.size(); ++k) {
            SamplerBinding b = a.samplers[k];
            if (!units.insert(b.textureUnit).second) continue;
            b.sampler = m_desc.findSampler(a.samplerNames[k]);
            if (!a.textureNames[k].empty()) b.texture = m_desc.findTexture(a.textureNames[k]);
            else if (b.sampler != kNoIndex) b.texture = m_desc.samplers[b.sampler].texture;
            out.samplers.push_back(b);
        }
    }
    std::sort(out.samplers.begin(), out.samplers.end(), [](const auto& a, const auto& b) { return a.textureUnit < b.textureUnit; });
    out.screenSpace = screenSpaceOf(out);
    for (uint32_t index : shaders) {
        const CompiledShader& shader = m_artifacts[index].shader;
        if (shader.stage == ShaderStage::Hull) out.patchControlPoints = inputPatchSize(shader.entryPoint);
        if (shader.stage == ShaderStage::Geometry && shader.glsl.find("layout(triangles_adjacency) in;") != std::string::npos)
            out.triangleAdjacency = true;
        if (shader.stage != ShaderStage::Pixel && shader.stage != ShaderStage::Compute &&
            (declaresBuiltIn(shader.spirv, kBuiltInLayer) || declaresBuiltIn(shader.spirv, kBuiltInViewportIndex)))
            out.layered = true;
    }
}

// N of the `InputPatch<T, N>` parameter of hull shader `entry` (3 when none is written).
uint32_t EffectCompiler::inputPatchSize(const std::string& entry) const {
    for (const auto& fn : m_scan.functions) {
        if (fn.name != entry) continue;
        for (const auto& param : fn.parameters) {
            const size_t at = param.text.find("InputPatch");
            if (at == std::string::npos) continue;
            const size_t comma = param.text.find(',', at), close = param.text.find('>', at);
            if (comma == std::string::npos || close == std::string::npos || close < comma) continue;
            const unsigned long n = std::strtoul(param.text.c_str() + comma + 1, nullptr, 0);
            if (n >= 1 && n <= 32) return uint32_t(n);
        }
    }
    return 3;
}

CompiledPass::ScreenSpace EffectCompiler::screenSpaceOf(const CompiledPass& pass) const {
    bool hasVertexShader = false, feedsLaterStages = false;
    for (uint32_t index : pass.shaders) {
        const ShaderStage stage = m_artifacts[index].shader.stage;
        hasVertexShader = hasVertexShader || stage == ShaderStage::Vertex;
        feedsLaterStages = feedsLaterStages || stage == ShaderStage::Geometry || stage == ShaderStage::Hull ||
                           stage == ShaderStage::Domain;
    }
    if (hasVertexShader && !feedsLaterStages && pass.vertexInputs.empty()) return CompiledPass::ScreenSpace::FromVertexId;
    bool readsPosition = false;
    for (const auto& in : pass.vertexInputs)
        if (in.semantic == "POSITION0" || in.semantic == "SV_POSITION0") readsPosition = true;
    if (!readsPosition) return CompiledPass::ScreenSpace::No;
    bool readsViewportSize = false;
    for (uint32_t index : pass.shaders) {
        const ShaderArtifact& a = m_artifacts[index];
        if (a.shader.stage == ShaderStage::Pixel) continue;
        for (const auto& member : a.usedMembers) {
            const uint32_t p = m_desc.findParameter(member);
            if (p == kNoIndex) continue;
            const ParameterDesc& parameter = m_desc.parameters[p];
            if (parameter.type.isMatrix()) return CompiledPass::ScreenSpace::No;
            if (a.shader.stage != ShaderStage::Vertex) continue;
            const auto& binding = parameter.hostBinding;
            if (binding && binding->value == HostValue::ViewportSize) readsViewportSize = true;
        }
    }
    if (readsViewportSize) return CompiledPass::ScreenSpace::Pixels;
    // Nothing that varies over a quad (no texture coordinate in or out, no texture, no use of
    // the pixel position):
    // the application's own clip-space geometry (the D3D10 tutorials' and MiniTri's first
    // triangle) is what shows, and a full-screen quad would be one flat colour. The host draws
    // its mesh through the pass instead, its positions taken as clip space.
    bool variesOverAQuad = !pass.samplers.empty();
    for (const auto& in : pass.vertexInputs) variesOverAQuad = variesOverAQuad || in.semantic.rfind("TEXCOORD", 0) == 0;
    for (uint32_t index : pass.shaders) {
        const ShaderArtifact& a = m_artifacts[index];
        if (a.shader.stage == ShaderStage::Pixel) {
            variesOverAQuad = variesOverAQuad || readsPixelPosition(a.shader.entryPoint);
            continue;
        }
        for (const auto& out : a.outputs) variesOverAQuad = variesOverAQuad || out.semantic.rfind("TEXCOORD", 0) == 0;
    }
    return variesOverAQuad ? CompiledPass::ScreenSpace::ClipSpace : CompiledPass::ScreenSpace::No;
}

// Whether pixel shader `entry` uses its SV_Position/VPOS input: a parameter of that semantic,
// or a member of a struct parameter, named in its body. HLSL declares it to match the vertex
// shader's outputs, so a declaration alone says nothing. True when the function is not found.
bool EffectCompiler::readsPixelPosition(const std::string& entry) const {
    const detail::HlslFunction* fn = m_scan.findFunction(entry);
    if (!fn || fn->end > m_desc.hlsl.text.size()) return true;
    const std::string_view text = m_desc.hlsl.text;
    const std::string_view definition = text.substr(fn->begin, fn->end - fn->begin);
    const size_t open = definition.find('{', definition.find(fn->name));
    if (open == std::string_view::npos) return true;
    const std::string_view body = definition.substr(open);
    auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    auto mentions = [&](std::string_view where, std::string_view word, bool afterDot) {
        for (size_t at = where.find(word); at != std::string_view::npos; at = where.find(word, at + 1)) {
            const bool before = at > 0 && (afterDot ? where[at - 1] == '.' : !isWordChar(where[at - 1]));
            const bool after = at + word.size() >= where.size() || !isWordChar(where[at + word.size()]);
            if ((afterDot ? before : (at == 0 || before)) && after) return true;
        }
        return false;
    };
    auto positionSemantic = [](std::string_view declaration) {
        std::string upperText;
        for (char c : declaration) upperText += char(std::toupper(static_cast<unsigned char>(c)));
        const size_t colon = upperText.rfind(':');
        if (colon == std::string::npos) return false;
        std::string semantic = upperText.substr(colon + 1);
        semantic.erase(0, semantic.find_first_not_of(" \t\r\n"));
        return semantic.rfind("SV_POSITION", 0) == 0 || semantic.rfind("VPOS", 0) == 0;
    };
    for (const auto& param : fn->parameters) {
        if (positionSemantic(param.text)) {
            if (mentions(body, param.name, false)) return true;
            continue;
        }
        // A struct parameter: its type is the word before the name.
        const size_t nameAt = param.text.rfind(param.name);
        if (nameAt == std::string::npos) continue;
        std::string_view typeText = std::string_view(param.text).substr(0, nameAt);
        while (!typeText.empty() && !isWordChar(typeText.back())) typeText.remove_suffix(1);
        size_t typeBegin = typeText.size();
        while (typeBegin > 0 && isWordChar(typeText[typeBegin - 1])) --typeBegin;
        const std::string type(typeText.substr(typeBegin));
        const size_t structAt = text.find("struct " + type);
        if (type.empty() || structAt == std::string_view::npos) continue;
        const size_t membersBegin = text.find('{', structAt), membersEnd = text.find('}', structAt);
        if (membersBegin == std::string_view::npos || membersEnd == std::string_view::npos) continue;
        const std::string_view members = text.substr(membersBegin + 1, membersEnd - membersBegin - 1);
        size_t from = 0;
        for (size_t semi = members.find(';'); semi != std::string_view::npos; from = semi + 1, semi = members.find(';', from)) {
            const std::string_view member = members.substr(from, semi - from);
            if (!positionSemantic(member)) continue;
            const size_t colon = member.rfind(':');
            std::string_view name = member.substr(0, colon);
            while (!name.empty() && !isWordChar(name.back())) name.remove_suffix(1);
            size_t nameBegin = name.size();
            while (nameBegin > 0 && isWordChar(name[nameBegin - 1])) --nameBegin;
            if (mentions(body, name.substr(nameBegin), true)) return true;
        }
    }
    return false;
}

// Members of struct parameters (the backend reflects them as "lights[1].Color") become
// parameters of the compiled effect's model, after the loader's own, so a host sets,
// previews and reloads them by name like any other parameter, as D3DX and FX11 let it;
// a pass uses a member when it uses the struct. Maps every block member to its parameter.
void addStructMemberParameters(CompiledEffect& effect) {
    auto& params = effect.desc.parameters;
    const uint32_t loaded = static_cast<uint32_t>(params.size());
    std::unordered_map<std::string, uint32_t> index;
    for (uint32_t i = 0; i < loaded; ++i) index.emplace(params[i].name, i);
    std::vector<uint32_t> structOf;  // per added member: its struct parameter
    for (auto& b : effect.blocks)
        for (auto& m : b.members) {
            auto it = index.find(m.name);
            const size_t cut = m.name.find_first_of(".[");
            if (it == index.end() && cut != std::string::npos) {
                const auto parent = index.find(m.name.substr(0, cut));
                if (parent != index.end() && parent->second < loaded && params[parent->second].type.base == BaseType::Struct) {
                    ParameterDesc member;
                    member.name = m.name;
                    member.type = m.type;
                    member.location = params[parent->second].location;
                    member.constantBuffer = params[parent->second].constantBuffer;
                    member.shared = params[parent->second].shared;
                    structOf.push_back(parent->second);
                    it = index.emplace(m.name, static_cast<uint32_t>(params.size())).first;
                    params.push_back(std::move(member));
                }
            }
            m.parameter = it == index.end() ? kNoIndex : it->second;
        }
    for (auto& technique : effect.techniques)
        for (auto& pass : technique.passes) {
            pass.parameterUsed.resize(params.size(), false);
            for (uint32_t k = loaded; k < params.size(); ++k) pass.parameterUsed[k] = pass.parameterUsed[structOf[k - loaded]];
        }
}

void EffectCompiler::run() {
    m_mainFile = !m_desc.hlsl.files.empty() ? m_desc.hlsl.files.front() : (!m_desc.path.empty() ? m_desc.path : "<effect>");
    m_scan = detail::scanHlsl(m_desc.hlsl.text);
    m_code = detail::withoutUniformParameterQualifiers(m_desc.hlsl.text, m_scan);
    m_deferred = detail::deferCallingInitializers(m_code, m_scan);
    for (const auto& d : m_deferred) {
        m_prologue += "#line " + std::to_string(d.line) + " \"" + (d.file.empty() ? m_mainFile : d.file) + "\"\n";
        m_prologue += std::string(d.column > 1 ? d.column - 1 : 0, ' ') + d.assignment + "\n";
    }
    planBindings();
    planPasses();
    m_unit = buildUnit();
    m_lines = std::make_unique<detail::SourceLines>(m_unit);

    if (m_cache.enabled() || m_options.memoryCache) {
        // Everything a shader's output depends on besides its source (unitFor) and identity:
        // tool versions, options, and the effect-wide texture units and block bindings.
        detail::ContentHash key;
        // Bump kOutputRevision when fxrt writes different GLSL/SPIR-V for the same input (a
        // rewrite or a fix-up): artifacts cached by an earlier build are then misses.
        constexpr const char* kOutputRevision = "output-3: std140 struct members, struct member reflection";
        key.add(compilerVersionString()).add(kOutputRevision).add(m_options.strict ? "strict" : "lenient");
        for (const auto& d : m_desc.defines) key.add(d);
        for (const auto& [name, binding] : m_plan.blockBindings) key.add("block").add(name).add(std::to_string(binding));
        for (const auto& [name, unit] : m_plan.samplerUnits) key.add("sampler").add(name).add(std::to_string(unit));
        for (const auto& [pair, unit] : m_plan.pairUnits)
            key.add("pair").add(pair.first).add(pair.second).add(std::to_string(unit));
        key.add(std::to_string(m_plan.nextFreeUnit)).add(std::to_string(m_plan.nextFreeBinding));
        m_effectKey = key.hex();
    }

    const std::vector<bool> wanted = wantedTechniques();
    CompiledEffect effect;
    for (size_t t = 0; t < m_desc.techniques.size(); ++t) {
        const TechniqueDesc& technique = m_desc.techniques[t];
        CompiledTechnique& ct = effect.techniques.emplace_back();
        ct.name = technique.name;
        ct.compiled = wanted[t];
        if (!ct.compiled) ++m_result.stats.techniquesSkipped;
        for (size_t p = 0; p < technique.passes.size(); ++p) {
            const PassDesc& pass = technique.passes[p];
            const PassPlan& plan = m_passPlans[t][p];
            CompiledPass& cp = ct.passes.emplace_back();
            cp.name = pass.name;
            cp.runnable = plan.runnable && ct.compiled;
            cp.notRunnable = plan.notRunnable;
            if (plan.runnable && !ct.compiled)
                cp.notRunnable.push_back({pass.location, "technique '" + technique.name +
                                                             "' was not compiled (not among the techniques requested)"});
            if (!cp.runnable) {
                cp.parameterUsed.assign(m_desc.parameters.size(), false);
                continue;
            }
            std::vector<uint32_t> shaders;
            std::string identity;
            const ShaderArtifact* producer = nullptr;
            for (size_t k = 0; k < plan.stages.size(); ++k) {
                if (m_options.cancel && m_options.cancel->load(std::memory_order_relaxed)) {
                    if (!m_cancelled) diags().error(pass.location, "compile cancelled");
                    m_cancelled = true;
                    cp.runnable = false;
                    cp.notRunnable.push_back({pass.location, "compile cancelled"});
                    break;
                }
                std::optional<uint32_t> index = compileStage(pass, plan, k, identity, producer);
                if (!index) {
                    cp.runnable = false;
                    cp.notRunnable.push_back({plan.stages[k].desc->location,
                                              std::string(stageNoun(plan.stages[k].desc->stage)) + " shader '" +
                                                  plan.stages[k].desc->entryPoint + "' failed to compile"});
                    break;
                }
                shaders.push_back(*index);
            }
            if (!cp.runnable) {
                cp.parameterUsed.assign(m_desc.parameters.size(), false);
                continue;
            }
            assemble(cp, pass, shaders);
        }
        ct.runnable = std::all_of(ct.passes.begin(), ct.passes.end(), [](const auto& p) { return p.runnable; });
    }

    // Effect-wide blocks: every stage declares the same layout; keep the first of each name.
    // The artifacts' last use: their shaders and layouts move into the effect.
    for (auto& a : m_artifacts) {
        CompiledShader& shader = effect.shaders.emplace_back(std::move(a.shader));
        shader.glslHash = detail::ContentHash().add(shader.glsl).hex();
        shader.inputs = std::move(a.inputs);
        shader.outputs = std::move(a.outputs);
        for (auto& b : a.blocks) {
            auto same = [&](const ParameterBlockLayout& x) { return x.name == b.name; };
            if (std::none_of(effect.blocks.begin(), effect.blocks.end(), same)) effect.blocks.push_back(std::move(b));
        }
    }
    m_artifacts.clear();
    // Last: nothing below reads m_desc, which the move may have emptied.
    effect.desc = m_movableDesc ? std::move(*m_movableDesc) : m_desc;
    addStructMemberParameters(effect);
    std::sort(effect.blocks.begin(), effect.blocks.end(), [](const auto& a, const auto& b) { return a.binding < b.binding; });
    effect.glslangSource = m_unit;
    m_result.effect = std::move(effect);
}

}  // namespace

CompileResult compileEffect(const EffectDesc& effect, const CompileOptions& options) {
    auto start = std::chrono::steady_clock::now();
    CompileResult result;
    EffectCompiler(effect, options, result).run();
    result.stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

CompileResult compileEffect(EffectDesc&& effect, const CompileOptions& options) {
    auto start = std::chrono::steady_clock::now();
    CompileResult result;
    EffectCompiler(std::move(effect), options, result).run();
    result.stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

std::string compilerProcessDescription() { return detail::hlslCompilerProcessDescription(); }

std::string compilerVersionString() {
    return detail::glslangVersionString() + "; " + detail::spirvCrossVersionString() + "; fxrt " + FXRT_VERSION;
}

}  // namespace fxrt
