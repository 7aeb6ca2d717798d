// SPIRV-Cross driver: the only file that includes SPIRV-Cross headers.
#include "fxrt/compile/spirv_backend.h"

#include <spirv-tools/optimizer.hpp>
#include <spirv_cross/spirv_glsl.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "fxrt/model/semantics.h"

#ifndef FXRT_SPIRV_CROSS_VERSION
#define FXRT_SPIRV_CROSS_VERSION "unknown"
#endif

namespace fxrt::detail {
namespace {

using spirv_cross::CompilerGLSL;
using spirv_cross::SPIRType;

struct DecorationEdit {
    std::optional<uint32_t> location, binding, builtIn, arrayStride;
};

// Writes the location/binding/builtin changes made through SPIRV-Cross into the binary, so the
// SPIR-V a GL_ARB_gl_spirv path would load agrees with the GLSL.
void patchSpirv(std::vector<uint32_t>& words, const std::unordered_map<uint32_t, DecorationEdit>& edits,
                const std::map<std::pair<uint32_t, uint32_t>, uint32_t>& memberOffsets) {
    constexpr uint32_t kOpDecorate = 71, kOpMemberDecorate = 72;
    for (size_t i = 5; i < words.size();) {
        uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
        if (count == 0) break;
        if (op == kOpMemberDecorate && count >= 5 && words[i + 3] == spv::DecorationOffset) {
            auto it = memberOffsets.find({words[i + 1], words[i + 2]});
            if (it != memberOffsets.end()) words[i + 4] = it->second;
        }
        if (op == kOpDecorate && count >= 4) {
            auto it = edits.find(words[i + 1]);
            if (it != edits.end()) {
                uint32_t decoration = words[i + 2];
                if (decoration == spv::DecorationLocation) {
                    if (it->second.builtIn) { words[i + 2] = spv::DecorationBuiltIn; words[i + 3] = *it->second.builtIn; }
                    else if (it->second.location) words[i + 3] = *it->second.location;
                } else if (decoration == spv::DecorationBinding && it->second.binding) {
                    words[i + 3] = *it->second.binding;
                } else if (decoration == spv::DecorationArrayStride && it->second.arrayStride) {
                    words[i + 3] = *it->second.arrayStride;
                }
            }
        }
        i += count;
    }
}

BaseType toBaseType(const SPIRType& t) {
    switch (t.basetype) {
        case SPIRType::Boolean: return BaseType::Bool;
        case SPIRType::Int: return BaseType::Int;
        case SPIRType::UInt: return BaseType::UInt;
        case SPIRType::Half: return BaseType::Half;
        case SPIRType::Double: return BaseType::Double;
        case SPIRType::Struct: return BaseType::Struct;
        case SPIRType::SampledImage: case SPIRType::Sampler: return BaseType::Sampler;
        case SPIRType::Image: return BaseType::Texture;
        default: return BaseType::Float;
    }
}

// HLSL's view: a row_major floatRxC is a SPIR-V matrix of R vectors of C components.
ValueType toValueType(const SPIRType& t, bool skipOuterArray = false) {
    ValueType v;
    v.base = toBaseType(t);
    v.columns = static_cast<uint8_t>(t.vecsize);
    v.rows = static_cast<uint8_t>(t.columns);
    size_t dims = t.array.size();
    if (skipOuterArray && dims > 0) --dims;
    if (dims > 0) v.arraySize = t.array[0];  // innermost dimension first in SPIRV-Cross
    return v;
}

uint32_t locationCount(const SPIRType& t, bool skipOuterArray) {
    uint32_t n = t.columns > 1 ? t.columns : 1;
    if (t.width == 64 && t.vecsize > 2) n *= 2;
    size_t dims = t.array.size();
    if (skipOuterArray && dims > 0) --dims;
    for (size_t i = 0; i < dims; ++i) n *= std::max<uint32_t>(t.array[i], 1);
    return n;
}

TextureKind toKind(const SPIRType& t) {
    switch (t.image.dim) {
        case spv::Dim1D: return TextureKind::Texture1D;
        case spv::Dim3D: return TextureKind::Texture3D;
        case spv::DimCube: return TextureKind::TextureCube;
        default: return t.image.arrayed ? TextureKind::Texture2DArray : TextureKind::Texture2D;
    }
}

uint32_t semanticIndex(const std::string& s, std::string& stem) {
    size_t k = s.size();
    while (k > 0 && std::isdigit(static_cast<unsigned char>(s[k - 1]))) --k;
    stem = s.substr(0, k);
    return k < s.size() ? static_cast<uint32_t>(std::stoul(s.substr(k))) : 0;
}

const char* compareOperator(CompareFunc f) {
    switch (f) {
        case CompareFunc::Less: return "<";
        case CompareFunc::Equal: return "==";
        case CompareFunc::LessEqual: return "<=";
        case CompareFunc::Greater: return ">";
        case CompareFunc::NotEqual: return "!=";
        case CompareFunc::GreaterEqual: return ">=";
        default: return nullptr;
    }
}

// Stages whose inputs (and, for hull shaders, outputs) are arrays over control points.
bool arrayedInputs(ShaderStage s) { return s == ShaderStage::Geometry || s == ShaderStage::Hull || s == ShaderStage::Domain; }

// Semantics of the inputs the entry point really reads. glslang's main() copies every declared
// input into the entry function's arguments, so only after inlining and dead-code elimination
// (on a copy; the real SPIR-V keeps its full layout) does an unread input disappear.
std::vector<std::string> readInputSemantics(const std::vector<uint32_t>& spirv) {
    spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
    optimizer.RegisterLegalizationPasses();
    optimizer.RegisterPass(spvtools::CreateAggressiveDCEPass());
    std::vector<uint32_t> optimized;
    std::vector<std::string> semantics;
    if (!optimizer.Run(spirv.data(), spirv.size(), &optimized)) return {};
    CompilerGLSL compiler(std::move(optimized));
    auto active = compiler.get_active_interface_variables();
    for (const auto& r : compiler.get_shader_resources().stage_inputs)
        if (active.count(r.id))
            semantics.push_back(normalizeSemantic(compiler.get_decoration_string(r.id, spv::DecorationHlslSemanticGOOGLE)));
    return semantics;
}

std::string glslType(const ValueType& t) {
    std::string_view scalar = t.base == BaseType::Int ? "int" : t.base == BaseType::UInt ? "uint" : t.base == BaseType::Bool ? "bool" : "float";
    if (t.columns <= 1) return std::string(scalar);
    std::string_view prefix = t.base == BaseType::Int ? "ivec" : t.base == BaseType::UInt ? "uvec" : t.base == BaseType::Bool ? "bvec" : "vec";
    return std::string(prefix) + std::to_string(t.columns);
}

// An input variable as SPIRV-Cross declares it, the text the GLSL edits look for.
std::string inputDeclaration(uint32_t location, const std::string& type, const std::string& name) {
    return "layout(location = " + std::to_string(location) + ") in " + type + " " + name + ";";
}

// Replaces the first `decl` in the GLSL, if it has one, with `replacement`.
void replaceDeclaration(std::string& glsl, const std::string& decl, const std::string& replacement) {
    if (size_t at = glsl.find(decl); at != std::string::npos) glsl.replace(at, decl.size(), replacement);
}

// GL links varyings only when both sides have the same type; D3D lets a stage read a prefix of
// what the previous one wrote (float4 written, float2 read) or more (missing = 0, 0, 0, 1).
// The input is redeclared with the producer's type and the old name becomes an expression.
void fixInputWidth(std::string& glsl, const std::string& name, uint32_t location, const ValueType& mine,
                   const ValueType& producer) {
    std::string decl = inputDeclaration(location, glslType(mine), name);
    size_t at = glsl.find(decl);
    if (at == std::string::npos) return;
    std::string wide = name + "_fxrtIn";
    std::string expr;
    if (mine.columns < producer.columns) {
        expr = wide + "." + std::string("xyzw").substr(0, mine.columns);
    } else {
        static const char* defaults[] = {"0", "0", "0", "1"};
        expr = glslType(mine) + "(" + wide;
        for (uint32_t c = producer.columns; c < mine.columns; ++c) expr += std::string(", ") + defaults[c];
        expr += ")";
    }
    std::string replacement = inputDeclaration(location, glslType(producer), wide) + "\n#define " + name + " (" + expr + ")";
    glsl.replace(at, decl.size(), replacement);
}

}  // namespace

// SPIRV-Cross output that Mesa's GLSL compiler rejects, fixed in the text:
// - HLSL any()/all() of a scalar becomes `any(x != 0.0)` with a bool argument, but GLSL's take
//   only bvecN: calls go to fxrt_any/fxrt_all overloads that also take a bool;
// - the one-line helpers SPIRV-Cross writes can come out twice for one type: later copies are
//   dropped; spvWorkaroundRowMajor (an identity that only forces a copy of a row-major matrix)
//   is also declared for mat4 where a mat4[N] is passed, so its calls become plain parentheses.
void fixGlslForMesa(std::string& glsl) {
    auto isIdent = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    bool usesAnyAll = false;
    for (const char* fn : {"any(", "all("}) {
        const std::string name(fn);
        for (size_t at = glsl.find(name); at != std::string::npos; at = glsl.find(name, at + 1)) {
            if (at > 0 && isIdent(glsl[at - 1])) continue;
            glsl.insert(at, "fxrt_");
            at += 5;
            usesAnyAll = true;
        }
    }
    if (usesAnyAll) {
        std::string overloads;
        for (const char* fn : {"any", "all"}) {
            overloads += std::string("bool fxrt_") + fn + "(bool b) { return b; }\n";
            for (const char* v : {"bvec2", "bvec3", "bvec4"})
                overloads += std::string("bool fxrt_") + fn + "(" + v + " b) { return " + fn + "(b); }\n";
        }
        // After the #version and #extension lines, which must come first.
        size_t insertAt = 0;
        for (size_t line = 0; line < glsl.size();) {
            const size_t end = glsl.find('\n', line);
            const std::string_view text(glsl.data() + line, (end == std::string::npos ? glsl.size() : end) - line);
            if (text.rfind("#version", 0) != 0 && text.rfind("#extension", 0) != 0 && !text.empty()) break;
            line = end == std::string::npos ? glsl.size() : end + 1;
            insertAt = line;
        }
        glsl.insert(insertAt, overloads);
    }
    std::vector<std::string> seen;
    std::string out;
    out.reserve(glsl.size());
    for (size_t line = 0; line < glsl.size();) {
        size_t end = glsl.find('\n', line);
        if (end == std::string::npos) end = glsl.size() - 1;
        const std::string text = glsl.substr(line, end - line + 1);
        line = end + 1;
        if (text.find(" spvWorkaroundRowMajor(") != std::string::npos && text.find('{') != std::string::npos) continue;
        const bool helper = text.find(" spv") != std::string::npos && text.find('{') != std::string::npos &&
                            text.find('}') != std::string::npos && !text.empty() && isIdent(text[0]);
        if (helper) {
            if (std::find(seen.begin(), seen.end(), text) != seen.end()) continue;
            seen.push_back(text);
        }
        out += text;
    }
    const std::string identity = "spvWorkaroundRowMajor(";
    for (size_t at = out.find(identity); at != std::string::npos; at = out.find(identity, at))
        out.replace(at, identity.size(), "(");
    glsl = std::move(out);
}

namespace {

using MemberOffsets = std::map<std::pair<uint32_t, uint32_t>, uint32_t>;  // (struct type, member) -> offset

uint32_t roundUp(uint32_t value, uint32_t multiple) { return (value + multiple - 1) / multiple * multiple; }

// glslang packs cbuffers the HLSL way (a float3 right after a float, at offset 4; a struct's
// members likewise), which GLSL cannot express; lays `structType` out as std140 (vectors at
// their size, arrays, matrices and structs at 16, a 16-byte multiple after a struct),
// nested structs and their array strides first. The host uploads by the reflected offsets,
// so nothing else changes. Returns the struct's size.
uint32_t layOutStd140(CompilerGLSL& compiler, uint32_t structTypeId, MemberOffsets& offsets,
                      std::unordered_map<uint32_t, DecorationEdit>& edits) {
    const SPIRType& type = compiler.get_type(structTypeId);
    uint32_t offset = 0;
    for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        const SPIRType& mt = compiler.get_type(type.member_types[i]);
        uint32_t align = 16;
        if (mt.basetype == SPIRType::Struct) {
            // GL matches a block across stages by its members' type names, and SPIRV-Cross
            // renames a block's struct ("Light_1") where the stage also has a local one of the
            // same HLSL name (glslang gives the block's copy uint for bool): one name everywhere.
            const std::string name = compiler.get_name(mt.self);
            constexpr std::string_view prefix = "fxrt_ub_";
            if (name.compare(0, prefix.size(), prefix) != 0) compiler.set_name(mt.self, std::string(prefix) + name);
            const uint32_t size = roundUp(layOutStd140(compiler, mt.self, offsets, edits), 16);
            if (mt.array.size() == 1 && compiler.type_struct_member_array_stride(type, i) != size) {
                compiler.set_decoration(type.member_types[i], spv::DecorationArrayStride, size);
                edits[type.member_types[i]].arrayStride = size;
            }
        } else if (mt.array.empty() && mt.columns == 1) {
            const uint32_t component = mt.width == 64 ? 8 : 4;
            align = mt.vecsize == 1 ? component : mt.vecsize == 2 ? 2 * component : 4 * component;
        }
        offset = roundUp(offset, align);
        if (compiler.type_struct_member_offset(type, i) != offset) {
            compiler.set_member_decoration(structTypeId, i, spv::DecorationOffset, offset);
            offsets[{structTypeId, i}] = offset;
        }
        offset += static_cast<uint32_t>(compiler.get_declared_struct_member_size(type, i));
        if (mt.basetype == SPIRType::Struct) offset = roundUp(offset, 16);
    }
    return offset;
}

BlockMember reflectMember(const CompilerGLSL& compiler, const SPIRType& type, uint32_t i, std::string name, uint32_t base) {
    const SPIRType& mt = compiler.get_type(type.member_types[i]);
    BlockMember m;
    m.name = std::move(name);
    m.type = toValueType(mt);
    m.offset = base + compiler.type_struct_member_offset(type, i);
    m.size = static_cast<uint32_t>(compiler.get_declared_struct_member_size(type, i));
    if (!mt.array.empty()) m.arrayStride = compiler.type_struct_member_array_stride(type, i);
    if (mt.columns > 1) m.matrixStride = compiler.type_struct_member_matrix_stride(type, i);
    m.rowMajor = compiler.has_member_decoration(type.self, i, spv::DecorationRowMajor);
    return m;
}

// More members than this in one struct parameter (a hostile `S s[100000]`) are not made
// parameters: the struct stays settable as a whole by nothing, with a warning.
constexpr size_t kMaxStructMembers = 4096;

// The numeric members of a struct-typed block member, each its own BlockMember named the
// way D3DX and FX11 name them ("lights[1].Color", "material.layers[0].scale"), at its
// offset in the block: the host sets them one by one like any parameter. Members of a
// multi-dimensional array of structs are left out.
void appendStructLeaves(const CompilerGLSL& compiler, const SPIRType& structType, const std::string& path, uint32_t base,
                        std::vector<BlockMember>& out) {
    for (uint32_t i = 0; i < structType.member_types.size() && out.size() <= kMaxStructMembers; ++i) {
        const SPIRType& mt = compiler.get_type(structType.member_types[i]);
        const std::string name = path + "." + compiler.get_member_name(structType.self, i);
        const uint32_t offset = base + compiler.type_struct_member_offset(structType, i);
        if (mt.basetype != SPIRType::Struct) {
            out.push_back(reflectMember(compiler, structType, i, name, base));
        } else if (mt.array.empty()) {
            appendStructLeaves(compiler, compiler.get_type(mt.self), name, offset, out);
        } else if (mt.array.size() == 1) {
            const uint32_t stride = compiler.type_struct_member_array_stride(structType, i);
            for (uint32_t e = 0; e < mt.array[0]; ++e)
                appendStructLeaves(compiler, compiler.get_type(mt.self), name + "[" + std::to_string(e) + "]", offset + e * stride, out);
        }
    }
}

// A uniform block's layout as the host sees it: every member by its HLSL name, then the
// members of struct-typed parameters (appendStructLeaves).
ParameterBlockLayout reflectBlock(const CompilerGLSL& compiler, uint32_t blockTypeId, std::string hlslName, uint32_t binding,
                                  Diagnostics& diagnostics, const SourceLocation& where) {
    const SPIRType& type = compiler.get_type(blockTypeId);
    ParameterBlockLayout block;
    block.glslName = hlslName == "$Global" ? "_Global" : hlslName;
    block.name = std::move(hlslName);
    block.binding = binding;
    block.size = static_cast<uint32_t>(compiler.get_declared_struct_size(type));
    std::vector<BlockMember> leaves;
    for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        std::string name = compiler.get_member_name(blockTypeId, i);
        // A global the code assigns was renamed by the front end (parse/hlsl_compat.h):
        // the host knows it by the user's name.
        constexpr std::string_view suffix = HlslSource::kUniformCopySuffix;
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            name.resize(name.size() - suffix.size());
        block.members.push_back(reflectMember(compiler, type, i, name, 0));
        const SPIRType& mt = compiler.get_type(type.member_types[i]);
        if (mt.basetype != SPIRType::Struct) continue;
        const SPIRType& element = compiler.get_type(mt.self);
        const uint32_t offset = block.members.back().offset;
        std::vector<BlockMember> members;
        if (mt.array.empty()) {
            appendStructLeaves(compiler, element, name, offset, members);
        } else if (mt.array.size() == 1) {
            for (uint32_t e = 0; e < mt.array[0] && members.size() <= kMaxStructMembers; ++e)
                appendStructLeaves(compiler, element, name + "[" + std::to_string(e) + "]", offset + e * block.members.back().arrayStride,
                                   members);
        }
        if (members.size() > kMaxStructMembers)
            diagnostics.warning(where, "struct parameter '" + name + "' has more than " + std::to_string(kMaxStructMembers) +
                                           " members; they are not parameters the host can set one by one");
        else
            leaves.insert(leaves.end(), members.begin(), members.end());
    }
    block.members.insert(block.members.end(), leaves.begin(), leaves.end());
    return block;
}

// What the interface steps leave for the GLSL edits after compile().
struct WidthFix { uint32_t input; uint32_t location; ValueType mine, producer; };
struct Unwritten { uint32_t input; uint32_t location; std::string semantic; };
struct SystemValue { uint32_t id; uint32_t location; ValueType type; std::string expr; };
// An array input read element by element from separate producer outputs (UINT32_MAX: unwritten).
struct SplitArray { uint32_t id; std::vector<uint32_t> locations; ValueType type; uint32_t count; };

// One stage input as the input steps see it.
struct StageInput {
    uint32_t id;
    const SPIRType& type;
    std::string semantic;
    bool patch, arrayed;  // arrayed: one element per control point (arrayedInputs)
};

CompilerGLSL::Options glsl450Options() {
    CompilerGLSL::Options options;
    options.version = 450;
    options.es = false;
    options.vulkan_semantics = false;
    return options;
}

// One runSpirvBackend call: SPIRV-Cross's compiler over the stage's SPIR-V, the decoration
// edits to write back into that SPIR-V, and what the GLSL needs fixed after compile().
// Every step may throw SPIRV-Cross's exceptions; runSpirvBackend reports them.
class StageTranslation {
public:
    StageTranslation(const BackendRequest& request, const std::vector<uint32_t>& spirv, ShaderArtifact& out,
                     Diagnostics& diagnostics, const SourceLocation& where,
                     std::unordered_map<uint32_t, DecorationEdit>& edits, MemberOffsets& memberOffsets)
        : m_request(request), m_stage(request.stage), m_spirv(spirv), m_out(out), m_diagnostics(diagnostics),
          m_where(where), m_edits(edits), m_memberOffsets(memberOffsets), m_compiler(spirv) {
        m_compiler.set_common_options(glsl450Options());
        m_res = m_compiler.get_shader_resources();
        m_active = m_compiler.get_active_interface_variables();
    }

    bool assignOutputs();
    void assignInputs();
    bool findMissingInputs();
    void bindUniformBlocks();
    void bindD3D9Samplers();
    void bindTextureSamplerPairs();
    std::string emitGlsl();

private:
    std::string semanticOf(uint32_t id) const {
        return normalizeSemantic(m_compiler.get_decoration_string(id, spv::DecorationHlslSemanticGOOGLE));
    }
    std::vector<spirv_cross::Resource> byLocation(const spirv_cross::SmallVector<spirv_cross::Resource>& list) const;
    void setLocation(uint32_t id, uint32_t location) {
        m_compiler.set_decoration(id, spv::DecorationLocation, location);
        m_edits[id].location = location;
    }
    void makeBuiltIn(uint32_t id, spv::BuiltIn builtIn) {
        m_compiler.unset_decoration(id, spv::DecorationLocation);
        m_compiler.set_decoration(id, spv::DecorationBuiltIn, builtIn);
        m_edits[id].builtIn = builtIn;
    }
    void setBinding(uint32_t id, uint32_t binding) {
        m_compiler.set_decoration(id, spv::DecorationBinding, binding);
        m_edits[id].binding = binding;
    }

    bool assignPixelOutput(uint32_t id, const SPIRType& type, const std::string& sem, const std::string& stem, uint32_t index);
    bool assignVaryingOutput(uint32_t id, const SPIRType& type, const std::string& sem, uint32_t& nextLocation);

    void recordInput(const StageInput& in, uint32_t location);
    bool asFragCoord(const StageInput& in);
    bool asSystemValue(const StageInput& in, uint32_t& unusedLocation);
    const InterfaceVariable* producerOutput(const std::string& semantic) const;
    bool asSplitArray(const StageInput& in, const InterfaceVariable* source);
    void assignInput(const StageInput& in, const InterfaceVariable* source, uint32_t& unusedLocation);

    void gatherSplitArray(std::string& glsl, const SplitArray& a) const;
    void defineSystemValue(std::string& glsl, const SystemValue& v) const;
    void declareUnwrittenInput(std::string& glsl, const Unwritten& u) const;
    void appendAlphaTest(std::string& glsl) const;

    const BackendRequest& m_request;
    const ShaderStage m_stage;
    const std::vector<uint32_t>& m_spirv;
    ShaderArtifact& m_out;
    Diagnostics& m_diagnostics;
    const SourceLocation& m_where;
    std::unordered_map<uint32_t, DecorationEdit>& m_edits;
    MemberOffsets& m_memberOffsets;
    CompilerGLSL m_compiler;
    spirv_cross::ShaderResources m_res;
    std::unordered_set<spirv_cross::VariableID> m_active;

    std::vector<uint32_t> m_outputIds, m_inputIds;  // parallel to out.outputs / out.inputs
    std::vector<Unwritten> m_unwritten;
    std::vector<WidthFix> m_widths;  // D3D lets a stage read fewer/more components than written
    std::vector<SplitArray> m_splitArrays;
    std::vector<SystemValue> m_systemValues;  // inputs GL has as built-ins of another shape
};

std::vector<spirv_cross::Resource> StageTranslation::byLocation(
    const spirv_cross::SmallVector<spirv_cross::Resource>& list) const {
    std::vector<spirv_cross::Resource> v(list.begin(), list.end());
    std::stable_sort(v.begin(), v.end(), [&](const auto& a, const auto& b) {
        return m_compiler.get_decoration(a.id, spv::DecorationLocation) < m_compiler.get_decoration(b.id, spv::DecorationLocation);
    });
    return v;
}

// Outputs: fragment targets by index, POSITION -> gl_Position, other varyings packed in
// declaration order (the consumer takes its locations from this list).
bool StageTranslation::assignOutputs() {
    uint32_t nextLocation = 0;
    std::map<std::string, uint32_t> semanticUses;
    for (const auto& r : byLocation(m_res.stage_outputs)) {
        std::string sem = semanticOf(r.id);
        const SPIRType& type = m_compiler.get_type(r.type_id);
        std::string stem;
        uint32_t index = semanticIndex(sem, stem);
        // glslang splits an array member (`float2 T[4] : TEXCOORD1`) into one output per
        // element, all with the array's semantic; D3D gives element i TEXCOORD(1 + i).
        if (uint32_t seen = semanticUses[sem]++; seen > 0 && m_stage != ShaderStage::Pixel) {
            index += seen;
            sem = stem + std::to_string(index);
        }
        const bool ok = m_stage == ShaderStage::Pixel ? assignPixelOutput(r.id, type, sem, stem, index)
                                                      : assignVaryingOutput(r.id, type, sem, nextLocation);
        if (!ok) return false;
    }
    return true;
}

bool StageTranslation::assignPixelOutput(uint32_t id, const SPIRType& type, const std::string& sem, const std::string& stem,
                                         uint32_t index) {
    if (stem == "COLOR" || stem == "SV_TARGET") {
        setLocation(id, index);
        m_compiler.set_name(id, "fxrt_Target" + std::to_string(index));
    } else if (stem == "DEPTH") {
        makeBuiltIn(id, spv::BuiltInFragDepth);
        return true;
    } else {
        m_diagnostics.error(m_where, "pixel shader output semantic '" + sem + "' is not a colour or depth output");
        return false;
    }
    m_out.outputs.push_back({sem, m_compiler.get_name(id), toValueType(type), index, 1, false});
    m_outputIds.push_back(id);
    return true;
}

bool StageTranslation::assignVaryingOutput(uint32_t id, const SPIRType& type, const std::string& sem, uint32_t& nextLocation) {
    const bool patch = m_compiler.has_decoration(id, spv::DecorationPatch);
    const bool arrayed = m_stage == ShaderStage::Hull && !patch;
    if (m_request.feedsRasterizer && (sem == "POSITION0" || sem == "SV_POSITION0")) {
        if (type.vecsize != 4 || type.columns != 1 || !type.array.empty()) {
            m_diagnostics.error(m_where, "output '" + sem + "' must be a float4 to become the clip-space position");
            return false;
        }
        makeBuiltIn(id, spv::BuiltInPosition);
        return true;
    }
    uint32_t count = locationCount(type, arrayed);
    setLocation(id, nextLocation);
    m_out.outputs.push_back({sem, m_compiler.get_name(id), toValueType(type, arrayed), nextLocation, count, patch});
    m_outputIds.push_back(id);
    nextLocation += count;
    return true;
}

// Inputs: vertex attributes keep glslang's locations; later stages take the producer's.
void StageTranslation::assignInputs() {
    uint32_t unusedLocation = 0;  // past everything the producer writes
    if (m_request.producerOutputs)
        for (const auto& o : *m_request.producerOutputs) unusedLocation = std::max(unusedLocation, o.location + o.locationCount);
    std::map<std::string, uint32_t> semanticUses;
    for (const auto& r : byLocation(m_res.stage_inputs)) {
        const SPIRType& type = m_compiler.get_type(r.type_id);
        if (m_stage == ShaderStage::Vertex) {
            recordInput({r.id, type, semanticOf(r.id), false, false}, m_compiler.get_decoration(r.id, spv::DecorationLocation));
            continue;
        }
        const bool patch = m_compiler.has_decoration(r.id, spv::DecorationPatch);
        StageInput in{r.id, type, semanticOf(r.id), patch, arrayedInputs(m_stage) && !patch};
        // As for outputs: an array member of an input struct (`float4 Offset[3] : TEXCOORD1`,
        // SMAA's) reaches here split into one input per element, all with the array's
        // semantic; element i is TEXCOORD(1 + i), where its producer wrote it.
        if (uint32_t seen = semanticUses[in.semantic]++; seen > 0) {
            std::string stem;
            const uint32_t index = semanticIndex(in.semantic, stem) + seen;
            in.semantic = stem + std::to_string(index);
        }
        if (asFragCoord(in) || asSystemValue(in, unusedLocation)) continue;
        const InterfaceVariable* source = producerOutput(in.semantic);
        if (!asSplitArray(in, source)) assignInput(in, source, unusedLocation);
    }
}

void StageTranslation::recordInput(const StageInput& in, uint32_t location) {
    m_out.inputs.push_back({in.semantic, m_compiler.get_name(in.id), toValueType(in.type, in.arrayed), location,
                            locationCount(in.type, in.arrayed), in.patch});
    m_inputIds.push_back(in.id);
}

bool StageTranslation::asFragCoord(const StageInput& in) {
    const std::string& sem = in.semantic;
    if (m_stage != ShaderStage::Pixel || !(sem == "POSITION0" || sem == "VPOS0" || sem == "SV_POSITION0") ||
        in.type.vecsize != 4 || !in.type.array.empty())
        return false;
    makeBuiltIn(in.id, spv::BuiltInFragCoord);
    return true;
}

// D3D9's pixel-shader system values of any width: VPOS (the pixel position; the float4 form
// is FragCoord, asFragCoord) and VFACE (> 0 on front faces, < 0 on back faces).
bool StageTranslation::asSystemValue(const StageInput& in, uint32_t& unusedLocation) {
    const std::string& sem = in.semantic;
    const SPIRType& type = in.type;
    if (m_stage != ShaderStage::Pixel || !(sem == "VPOS0" || sem == "VFACE0") || !type.array.empty() || type.columns != 1 ||
        type.basetype != SPIRType::Float)
        return false;
    static const char* swizzles[] = {"", ".x", ".xy", ".xyz", ""};
    std::string expr = sem == "VFACE0" ? "(gl_FrontFacing ? 1.0 : -1.0)"
                                       : std::string("(gl_FragCoord") + swizzles[std::min(type.vecsize, 4u)] + ")";
    if (sem == "VFACE0" && type.vecsize > 1) expr = "vec" + std::to_string(type.vecsize) + expr;
    setLocation(in.id, unusedLocation);
    m_systemValues.push_back({in.id, unusedLocation, toValueType(type), expr});
    unusedLocation += 1;
    return true;
}

// The producer's output of that semantic (the last, should there be two); nullptr for none.
const InterfaceVariable* StageTranslation::producerOutput(const std::string& semantic) const {
    const InterfaceVariable* source = nullptr;
    if (m_request.producerOutputs)
        for (const auto& o : *m_request.producerOutputs)
            if (o.semantic == semantic) source = &o;
    return source;
}

// An array input whose elements the producer wrote one by one (TEXCOORD1..N).
bool StageTranslation::asSplitArray(const StageInput& in, const InterfaceVariable* source) {
    const SPIRType& type = in.type;
    if (!source || in.arrayed || type.array.size() != 1 || source->type.arraySize != 0 || in.patch || type.columns != 1 ||
        !m_request.producerOutputs)
        return false;
    std::string stem;
    const uint32_t first = semanticIndex(in.semantic, stem);
    SplitArray split{in.id, {}, toValueType(type), uint32_t(type.array[0])};
    split.type.arraySize = 0;
    for (uint32_t i = 0; i < split.count; ++i) {
        const InterfaceVariable* o = producerOutput(stem + std::to_string(first + i));
        split.locations.push_back(o ? o->location : UINT32_MAX);
    }
    setLocation(in.id, source->location);
    m_splitArrays.push_back(std::move(split));
    recordInput(in, source->location);
    return true;
}

// An input at its producer's location, or past the producer's outputs when it writes none
// (findMissingInputs decides what that means); a width D3D allows but GL does not link is
// fixed in the GLSL.
void StageTranslation::assignInput(const StageInput& in, const InterfaceVariable* source, uint32_t& unusedLocation) {
    uint32_t loc = 0;
    if (source) loc = source->location;
    else {
        m_unwritten.push_back({static_cast<uint32_t>(m_inputIds.size()), unusedLocation, in.semantic});
        loc = unusedLocation;
        unusedLocation += locationCount(in.type, in.arrayed);
    }
    ValueType mine = toValueType(in.type, in.arrayed);
    if (source && !in.arrayed && mine.arraySize == 0 && source->type.arraySize == 0 && !mine.isMatrix() &&
        !source->type.isMatrix() && mine.base == source->type.base && mine.columns != source->type.columns)
        m_widths.push_back({static_cast<uint32_t>(m_inputIds.size()), loc, mine, source->type});
    setLocation(in.id, loc);
    recordInput(in, loc);
}

// An input nothing writes: an error if the code reads it; if it is only declared (D3D
// accepts that) it becomes a zero-valued global (declareUnwrittenInput), so GL has nothing to
// link. True when the code reads one: out.missingInputs names them.
bool StageTranslation::findMissingInputs() {
    if (m_unwritten.empty()) return false;
    std::vector<std::string> read = readInputSemantics(m_spirv);
    for (const auto& u : m_unwritten)
        if (!m_request.defaultUnwrittenInputs && std::find(read.begin(), read.end(), u.semantic) != read.end())
            m_out.missingInputs.push_back(u.semantic);
    return !m_out.missingInputs.empty();
}

// Uniform blocks: one fixed binding per block name, the layout reflected member by member.
void StageTranslation::bindUniformBlocks() {
    for (const auto& r : m_res.uniform_buffers) {
        std::string name = m_compiler.get_name(r.id);
        const std::string& blockName = m_compiler.get_name(r.base_type_id);
        std::string hlslName = blockName.empty() ? name : blockName;
        auto it = m_request.plan->blockBindings.find(hlslName);
        uint32_t binding = it != m_request.plan->blockBindings.end() ? it->second : m_request.plan->nextFreeBinding;
        setBinding(r.id, binding);
        layOutStd140(m_compiler, r.base_type_id, m_memberOffsets, m_edits);
        ParameterBlockLayout block = reflectBlock(m_compiler, r.base_type_id, hlslName, binding, m_diagnostics, m_where);
        if (m_active.count(r.id)) {
            for (const auto& range : m_compiler.get_active_buffer_ranges(r.id))
                m_out.usedMembers.push_back(block.members[range.index].name);
        }
        m_out.blocks.push_back(std::move(block));
    }
}

// D3D9 samplers: one unit per effect sampler.
void StageTranslation::bindD3D9Samplers() {
    for (const auto& r : m_res.sampled_images) {
        std::string name = m_compiler.get_name(r.id);
        auto it = m_request.plan->samplerUnits.find(name);
        uint32_t unit = it != m_request.plan->samplerUnits.end() ? it->second : m_request.plan->nextFreeUnit;
        setBinding(r.id, unit);
        if (!m_active.count(r.id)) continue;
        SamplerBinding b;
        b.textureUnit = unit;
        b.kind = toKind(m_compiler.get_type(r.type_id));
        b.glslName = name;
        m_out.samplers.push_back(b);
        m_out.samplerNames.push_back(name);
        m_out.textureNames.push_back("");
    }
}

// D3D10 Texture + SamplerState: GL has only combined samplers; one unit per used pair.
void StageTranslation::bindTextureSamplerPairs() {
    if (m_res.separate_images.empty()) return;
    // Texture.Load() (texelFetch) uses an image with no sampler; GL still needs a combined
    // sampler for it, whose filtering texelFetch ignores.
    if (uint32_t dummy = m_compiler.build_dummy_sampler_for_combined_images()) m_compiler.set_name(dummy, "fxrtTexelFetch");
    m_compiler.build_combined_image_samplers();
    uint32_t extra = m_request.plan->nextFreeUnit;
    for (const auto& c : m_compiler.get_combined_image_samplers()) {
        std::string tex = m_compiler.get_name(c.image_id), smp = m_compiler.get_name(c.sampler_id);
        auto it = m_request.plan->pairUnits.find({tex, smp});
        uint32_t unit = it != m_request.plan->pairUnits.end() ? it->second : extra++;
        std::string glslName = "fxrt_" + tex + "_" + smp;
        m_compiler.set_name(c.combined_id, glslName);
        m_compiler.set_decoration(c.combined_id, spv::DecorationBinding, unit);  // a new variable: no edit to the SPIR-V
        SamplerBinding b;
        b.textureUnit = unit;
        b.kind = toKind(m_compiler.get_type(m_compiler.get_type_from_variable(c.image_id).self));
        b.glslName = glslName;
        m_out.samplers.push_back(b);
        m_out.samplerNames.push_back(smp);
        m_out.textureNames.push_back(tex);
    }
}

// The GLSL, with what SPIRV-Cross cannot express edited into its text.
std::string StageTranslation::emitGlsl() {
    std::string glsl = m_compiler.compile();
    // Report the names the GLSL really uses (SPIRV-Cross renames "@entryPointOutput.uv").
    for (size_t i = 0; i < m_outputIds.size(); ++i) m_out.outputs[i].name = m_compiler.get_name(m_outputIds[i]);
    for (size_t i = 0; i < m_inputIds.size(); ++i) m_out.inputs[i].name = m_compiler.get_name(m_inputIds[i]);
    for (const auto& w : m_widths) fixInputWidth(glsl, m_out.inputs[w.input].name, w.location, w.mine, w.producer);
    for (const auto& a : m_splitArrays) gatherSplitArray(glsl, a);
    for (const auto& v : m_systemValues) defineSystemValue(glsl, v);
    for (const auto& u : m_unwritten) declareUnwrittenInput(glsl, u);
    if (m_request.alphaTest && m_stage == ShaderStage::Pixel) appendAlphaTest(glsl);
    fixGlslForMesa(glsl);
    return glsl;
}

// The array becomes a plain global, filled at the top of main() from one input per element.
void StageTranslation::gatherSplitArray(std::string& glsl, const SplitArray& a) const {
    const std::string name = m_compiler.get_name(a.id), type = glslType(a.type);
    const std::string decl = inputDeclaration(a.locations.front(), type, name + "[" + std::to_string(a.count) + "]");
    size_t at = glsl.find(decl);
    const size_t body = glsl.find("void main()\n{\n");
    if (at == std::string::npos || body == std::string::npos || body < at) return;
    std::string elements, gather = "    " + name + " = " + type + "[" + std::to_string(a.count) + "](";
    for (uint32_t i = 0; i < a.count; ++i) {
        const std::string element = name + "_fxrtElement" + std::to_string(i);
        if (a.locations[i] == UINT32_MAX) {
            gather += std::string(i ? ", " : "") + type + "(0)";  // not written by the previous stage
            continue;
        }
        elements += inputDeclaration(a.locations[i], type, element) + "\n";
        gather += (i ? ", " : "") + element;
    }
    glsl.insert(body + std::string("void main()\n{\n").size(), gather + ");\n");
    glsl.replace(at, decl.size(), elements + type + " " + name + "[" + std::to_string(a.count) + "];");
}

void StageTranslation::defineSystemValue(std::string& glsl, const SystemValue& v) const {
    const std::string name = m_compiler.get_name(v.id);
    replaceDeclaration(glsl, inputDeclaration(v.location, glslType(v.type), name), "#define " + name + " " + v.expr);
}

// Declared but never written: a global with D3D9's default (COLOR white with
// defaultUnwrittenInputs, else 0).
void StageTranslation::declareUnwrittenInput(std::string& glsl, const Unwritten& u) const {
    const InterfaceVariable& in = m_out.inputs[u.input];
    if (in.type.arraySize != 0 || in.type.isMatrix()) return;
    const std::string type = glslType(in.type);
    const bool white = m_request.defaultUnwrittenInputs && in.semantic.compare(0, 5, "COLOR") == 0;
    replaceDeclaration(glsl, inputDeclaration(u.location, type, in.name),
                       type + " " + in.name + " = " + type + (white ? "(1)" : "(0)") + ";  // " + in.semantic +
                           ": not written by the previous stage");
}

void StageTranslation::appendAlphaTest(std::string& glsl) const {
    const char* op = compareOperator(m_request.alphaTest->func);
    bool hasTarget0 = std::any_of(m_out.outputs.begin(), m_out.outputs.end(), [](const auto& o) { return o.location == 0; });
    size_t close = glsl.rfind('}');  // SPIRV-Cross emits main() last
    if (!hasTarget0 || close == std::string::npos || m_request.alphaTest->func == CompareFunc::Always) return;
    char ref[64];
    std::snprintf(ref, sizeof ref, "%.9g", static_cast<double>(m_request.alphaTest->ref));
    std::string test = op ? std::string("    if (!(fxrt_Target0.a ") + op + " " + ref + ")) discard;\n"
                          : std::string("    discard;\n");  // AlphaFunc = Never
    glsl.insert(close, "    // D3D9 alpha test (GL core has none)\n" + test);
}

}  // namespace

std::string spirvCrossVersionString() { return std::string("SPIRV-Cross ") + FXRT_SPIRV_CROSS_VERSION; }

bool runSpirvBackend(const BackendRequest& request, ShaderArtifact& out, Diagnostics& diagnostics,
                     const SourceLocation& where) {
    std::vector<uint32_t> spirv = *request.spirv;
    std::unordered_map<uint32_t, DecorationEdit> edits;
    MemberOffsets memberOffsets;
    try {
        StageTranslation stage(request, spirv, out, diagnostics, where, edits, memberOffsets);
        if (!stage.assignOutputs()) return false;
        stage.assignInputs();
        if (stage.findMissingInputs()) return true;  // the caller reports them at the pass
        stage.bindUniformBlocks();
        stage.bindD3D9Samplers();
        stage.bindTextureSamplerPairs();
        out.shader.glsl = stage.emitGlsl();
    } catch (const std::exception& e) {
        diagnostics.error(where, std::string("SPIRV-Cross: ") + e.what());
        return false;
    }
    patchSpirv(spirv, edits, memberOffsets);
    out.shader.stage = request.stage;
    out.shader.spirv = std::move(spirv);
    return true;
}

}  // namespace fxrt::detail
