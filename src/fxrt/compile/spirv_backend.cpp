// SPIRV-Cross driver: the only file that includes SPIRV-Cross headers.
#include "fxrt/compile/spirv_backend.h"

#include <spirv-tools/optimizer.hpp>
#include <spirv_cross/spirv_glsl.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <unordered_map>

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

// GL links varyings only when both sides have the same type; D3D lets a stage read a prefix of
// what the previous one wrote (float4 written, float2 read) or more (missing = 0, 0, 0, 1).
// The input is redeclared with the producer's type and the old name becomes an expression.
void fixInputWidth(std::string& glsl, const std::string& name, uint32_t location, const ValueType& mine,
                   const ValueType& producer) {
    std::string decl = "layout(location = " + std::to_string(location) + ") in " + glslType(mine) + " " + name + ";";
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
    std::string replacement = "layout(location = " + std::to_string(location) + ") in " + glslType(producer) + " " + wide +
                              ";\n#define " + name + " (" + expr + ")";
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

}  // namespace

std::string spirvCrossVersionString() { return std::string("SPIRV-Cross ") + FXRT_SPIRV_CROSS_VERSION; }

bool runSpirvBackend(const BackendRequest& request, ShaderArtifact& out, Diagnostics& diagnostics,
                     const SourceLocation& where) {
    std::vector<uint32_t> spirv = *request.spirv;
    std::unordered_map<uint32_t, DecorationEdit> edits;
    MemberOffsets memberOffsets;
    const ShaderStage stage = request.stage;
    try {
        CompilerGLSL compiler(spirv);
        CompilerGLSL::Options options;
        options.version = 450;
        options.es = false;
        options.vulkan_semantics = false;
        compiler.set_common_options(options);

        spirv_cross::ShaderResources res = compiler.get_shader_resources();
        std::vector<uint32_t> outputIds, inputIds;  // parallel to out.outputs / out.inputs
        struct WidthFix { uint32_t input; uint32_t location; ValueType mine, producer; };
        struct Unwritten { uint32_t input; uint32_t location; std::string semantic; };
        std::vector<Unwritten> unwritten;
        std::vector<WidthFix> widths;  // D3D lets a stage read fewer/more components than written
        struct SystemValue { uint32_t id; uint32_t location; ValueType type; std::string expr; };
        // Array inputs read element by element from separate producer outputs (UINT32_MAX: unwritten).
        struct SplitArray { uint32_t id; std::vector<uint32_t> locations; ValueType type; uint32_t count; };
        std::vector<SplitArray> splitArrays;
        std::vector<SystemValue> systemValues;  // inputs GL has as built-ins of another shape
        auto active = compiler.get_active_interface_variables();

        auto semanticOf = [&](uint32_t id) {
            return normalizeSemantic(compiler.get_decoration_string(id, spv::DecorationHlslSemanticGOOGLE));
        };
        auto byLocation = [&](spirv_cross::SmallVector<spirv_cross::Resource> list) {
            std::vector<spirv_cross::Resource> v(list.begin(), list.end());
            std::stable_sort(v.begin(), v.end(), [&](const auto& a, const auto& b) {
                return compiler.get_decoration(a.id, spv::DecorationLocation) <
                       compiler.get_decoration(b.id, spv::DecorationLocation);
            });
            return v;
        };

        // Outputs: fragment targets by index, POSITION -> gl_Position, other varyings packed in
        // declaration order (the consumer takes its locations from this list).
        uint32_t nextLocation = 0;
        std::map<std::string, uint32_t> outputSemanticUses;
        for (const auto& r : byLocation(res.stage_outputs)) {
            std::string sem = semanticOf(r.id);
            const SPIRType& type = compiler.get_type(r.type_id);
            std::string stem;
            uint32_t index = semanticIndex(sem, stem);
            // glslang splits an array member (`float2 T[4] : TEXCOORD1`) into one output per
            // element, all with the array's semantic; D3D gives element i TEXCOORD(1 + i).
            if (uint32_t seen = outputSemanticUses[sem]++; seen > 0 && stage != ShaderStage::Pixel) {
                index += seen;
                sem = stem + std::to_string(index);
            }
            bool patch = compiler.has_decoration(r.id, spv::DecorationPatch);
            bool arrayed = stage == ShaderStage::Hull && !patch;
            if (stage == ShaderStage::Pixel) {
                if (stem == "COLOR" || stem == "SV_TARGET") {
                    compiler.set_decoration(r.id, spv::DecorationLocation, index);
                    edits[r.id].location = index;
                    compiler.set_name(r.id, "fxrt_Target" + std::to_string(index));
                } else if (stem == "DEPTH") {
                    compiler.unset_decoration(r.id, spv::DecorationLocation);
                    compiler.set_decoration(r.id, spv::DecorationBuiltIn, spv::BuiltInFragDepth);
                    edits[r.id].builtIn = spv::BuiltInFragDepth;
                    continue;
                } else {
                    diagnostics.error(where, "pixel shader output semantic '" + sem + "' is not a colour or depth output");
                    return false;
                }
                out.outputs.push_back({sem, compiler.get_name(r.id), toValueType(type), index, 1, false});
                outputIds.push_back(r.id);
                continue;
            }
            if (request.feedsRasterizer && (sem == "POSITION0" || sem == "SV_POSITION0")) {
                if (type.vecsize != 4 || type.columns != 1 || !type.array.empty()) {
                    diagnostics.error(where, "output '" + sem + "' must be a float4 to become the clip-space position");
                    return false;
                }
                compiler.unset_decoration(r.id, spv::DecorationLocation);
                compiler.set_decoration(r.id, spv::DecorationBuiltIn, spv::BuiltInPosition);
                edits[r.id].builtIn = spv::BuiltInPosition;
                continue;
            }
            uint32_t count = locationCount(type, arrayed);
            compiler.set_decoration(r.id, spv::DecorationLocation, nextLocation);
            edits[r.id].location = nextLocation;
            out.outputs.push_back({sem, compiler.get_name(r.id), toValueType(type, arrayed), nextLocation, count, patch});
            outputIds.push_back(r.id);
            nextLocation += count;
        }

        // Inputs: vertex attributes keep glslang's locations; later stages take the producer's.
        uint32_t unusedLocation = 0;
        if (request.producerOutputs)
            for (const auto& o : *request.producerOutputs) unusedLocation = std::max(unusedLocation, o.location + o.locationCount);
        std::map<std::string, uint32_t> inputSemanticUses;
        for (const auto& r : byLocation(res.stage_inputs)) {
            std::string sem = semanticOf(r.id);
            const SPIRType& type = compiler.get_type(r.type_id);
            bool patch = compiler.has_decoration(r.id, spv::DecorationPatch);
            bool arrayed = arrayedInputs(stage) && !patch;
            if (stage == ShaderStage::Vertex) {
                uint32_t loc = compiler.get_decoration(r.id, spv::DecorationLocation);
                out.inputs.push_back({sem, compiler.get_name(r.id), toValueType(type), loc, locationCount(type, false), false});
                inputIds.push_back(r.id);
                continue;
            }
            // As for outputs: an array member of an input struct (`float4 Offset[3] : TEXCOORD1`,
            // SMAA's) reaches here split into one input per element, all with the array's
            // semantic; element i is TEXCOORD(1 + i), where its producer wrote it.
            if (uint32_t seen = inputSemanticUses[sem]++; seen > 0) {
                std::string stem;
                const uint32_t index = semanticIndex(sem, stem) + seen;
                sem = stem + std::to_string(index);
            }
            if (stage == ShaderStage::Pixel && (sem == "POSITION0" || sem == "VPOS0" || sem == "SV_POSITION0") &&
                type.vecsize == 4 && type.array.empty()) {
                compiler.unset_decoration(r.id, spv::DecorationLocation);
                compiler.set_decoration(r.id, spv::DecorationBuiltIn, spv::BuiltInFragCoord);
                edits[r.id].builtIn = spv::BuiltInFragCoord;
                continue;
            }
            // D3D9's pixel-shader system values of any width: VPOS (the pixel position; the
            // float4 form is FragCoord above) and VFACE (> 0 on front faces, < 0 on back faces).
            if (stage == ShaderStage::Pixel && (sem == "VPOS0" || sem == "VFACE0") && type.array.empty() &&
                type.columns == 1 && type.basetype == SPIRType::Float) {
                static const char* swizzles[] = {"", ".x", ".xy", ".xyz", ""};
                std::string expr = sem == "VFACE0" ? "(gl_FrontFacing ? 1.0 : -1.0)"
                                                   : std::string("(gl_FragCoord") + swizzles[std::min(type.vecsize, 4u)] + ")";
                if (sem == "VFACE0" && type.vecsize > 1) expr = "vec" + std::to_string(type.vecsize) + expr;
                compiler.set_decoration(r.id, spv::DecorationLocation, unusedLocation);
                edits[r.id].location = unusedLocation;
                systemValues.push_back({r.id, unusedLocation, toValueType(type), expr});
                unusedLocation += 1;
                continue;
            }
            const InterfaceVariable* source = nullptr;
            if (request.producerOutputs)
                for (const auto& o : *request.producerOutputs)
                    if (o.semantic == sem) source = &o;
            // An array input whose elements the producer wrote one by one (TEXCOORD1..N).
            if (source && !arrayed && type.array.size() == 1 && source->type.arraySize == 0 && !patch &&
                type.columns == 1 && request.producerOutputs) {
                std::string stem;
                const uint32_t first = semanticIndex(sem, stem);
                SplitArray split{r.id, {}, toValueType(type), uint32_t(type.array[0])};
                split.type.arraySize = 0;
                for (uint32_t i = 0; i < split.count; ++i) {
                    const std::string element = stem + std::to_string(first + i);
                    const InterfaceVariable* o = nullptr;
                    for (const auto& candidate : *request.producerOutputs)
                        if (candidate.semantic == element) o = &candidate;
                    split.locations.push_back(o ? o->location : UINT32_MAX);
                }
                compiler.set_decoration(r.id, spv::DecorationLocation, source->location);
                edits[r.id].location = source->location;
                splitArrays.push_back(std::move(split));
                out.inputs.push_back({sem, compiler.get_name(r.id), toValueType(type, arrayed), source->location,
                                      locationCount(type, arrayed), patch});
                inputIds.push_back(r.id);
                continue;
            }
            uint32_t loc = 0;
            if (source) loc = source->location;
            else {
                unwritten.push_back({static_cast<uint32_t>(inputIds.size()), unusedLocation, sem});
                loc = unusedLocation;
                unusedLocation += locationCount(type, arrayed);
            }
            ValueType mine = toValueType(type, arrayed);
            if (source && !arrayed && mine.arraySize == 0 && source->type.arraySize == 0 && !mine.isMatrix() &&
                !source->type.isMatrix() && mine.base == source->type.base && mine.columns != source->type.columns)
                widths.push_back({static_cast<uint32_t>(inputIds.size()), loc, mine, source->type});
            compiler.set_decoration(r.id, spv::DecorationLocation, loc);
            edits[r.id].location = loc;
            out.inputs.push_back({sem, compiler.get_name(r.id), toValueType(type, arrayed), loc, locationCount(type, arrayed), patch});
            inputIds.push_back(r.id);
        }
        // An input nothing writes: an error if the code reads it; if it is only declared (D3D
        // accepts that) it becomes a zero-valued global below, so GL has nothing to link.
        if (!unwritten.empty()) {
            std::vector<std::string> read = readInputSemantics(spirv);
            for (const auto& u : unwritten)
                if (!request.defaultUnwrittenInputs && std::find(read.begin(), read.end(), u.semantic) != read.end())
                    out.missingInputs.push_back(u.semantic);
            if (!out.missingInputs.empty()) return true;  // the caller reports them at the pass
        }

        // Uniform blocks: one fixed binding per block name, the layout reflected member by member.
        for (const auto& r : res.uniform_buffers) {
            std::string name = compiler.get_name(r.id);
            const std::string& blockName = compiler.get_name(r.base_type_id);
            std::string hlslName = blockName.empty() ? name : blockName;
            auto it = request.plan->blockBindings.find(hlslName);
            uint32_t binding = it != request.plan->blockBindings.end() ? it->second : request.plan->nextFreeBinding;
            compiler.set_decoration(r.id, spv::DecorationBinding, binding);
            edits[r.id].binding = binding;
            layOutStd140(compiler, r.base_type_id, memberOffsets, edits);
            ParameterBlockLayout block = reflectBlock(compiler, r.base_type_id, hlslName, binding, diagnostics, where);
            if (active.count(r.id)) {
                for (const auto& range : compiler.get_active_buffer_ranges(r.id))
                    out.usedMembers.push_back(block.members[range.index].name);
            }
            out.blocks.push_back(std::move(block));
        }

        // D3D9 samplers: one unit per effect sampler.
        for (const auto& r : res.sampled_images) {
            std::string name = compiler.get_name(r.id);
            auto it = request.plan->samplerUnits.find(name);
            uint32_t unit = it != request.plan->samplerUnits.end() ? it->second : request.plan->nextFreeUnit;
            compiler.set_decoration(r.id, spv::DecorationBinding, unit);
            edits[r.id].binding = unit;
            if (!active.count(r.id)) continue;
            SamplerBinding b;
            b.textureUnit = unit;
            b.kind = toKind(compiler.get_type(r.type_id));
            b.glslName = name;
            out.samplers.push_back(b);
            out.samplerNames.push_back(name);
            out.textureNames.push_back("");
        }
        // D3D10 Texture + SamplerState: GL has only combined samplers; one unit per used pair.
        if (!res.separate_images.empty()) {
            // Texture.Load() (texelFetch) uses an image with no sampler; GL still needs a
            // combined sampler for it, whose filtering texelFetch ignores.
            if (uint32_t dummy = compiler.build_dummy_sampler_for_combined_images()) compiler.set_name(dummy, "fxrtTexelFetch");
            compiler.build_combined_image_samplers();
            uint32_t extra = request.plan->nextFreeUnit;
            for (const auto& c : compiler.get_combined_image_samplers()) {
                std::string tex = compiler.get_name(c.image_id), smp = compiler.get_name(c.sampler_id);
                auto it = request.plan->pairUnits.find({tex, smp});
                uint32_t unit = it != request.plan->pairUnits.end() ? it->second : extra++;
                std::string glslName = "fxrt_" + tex + "_" + smp;
                compiler.set_name(c.combined_id, glslName);
                compiler.set_decoration(c.combined_id, spv::DecorationBinding, unit);
                SamplerBinding b;
                b.textureUnit = unit;
                b.kind = toKind(compiler.get_type(compiler.get_type_from_variable(c.image_id).self));
                b.glslName = glslName;
                out.samplers.push_back(b);
                out.samplerNames.push_back(smp);
                out.textureNames.push_back(tex);
            }
        }

        std::string glsl = compiler.compile();
        // Report the names the GLSL really uses (SPIRV-Cross renames "@entryPointOutput.uv").
        for (size_t i = 0; i < outputIds.size(); ++i) out.outputs[i].name = compiler.get_name(outputIds[i]);
        for (size_t i = 0; i < inputIds.size(); ++i) out.inputs[i].name = compiler.get_name(inputIds[i]);
        for (const auto& w : widths) fixInputWidth(glsl, out.inputs[w.input].name, w.location, w.mine, w.producer);
        for (const auto& a : splitArrays) {
            const std::string name = compiler.get_name(a.id), type = glslType(a.type);
            const std::string decl = "layout(location = " + std::to_string(a.locations.front()) + ") in " + type + " " +
                                     name + "[" + std::to_string(a.count) + "];";
            size_t at = glsl.find(decl);
            const size_t body = glsl.find("void main()\n{\n");
            if (at == std::string::npos || body == std::string::npos || body < at) continue;
            std::string elements, gather = "    " + name + " = " + type + "[" + std::to_string(a.count) + "](";
            for (uint32_t i = 0; i < a.count; ++i) {
                const std::string element = name + "_fxrtElement" + std::to_string(i);
                if (a.locations[i] == UINT32_MAX) {
                    gather += std::string(i ? ", " : "") + type + "(0)";  // not written by the previous stage
                    continue;
                }
                elements += "layout(location = " + std::to_string(a.locations[i]) + ") in " + type + " " + element + ";\n";
                gather += (i ? ", " : "") + element;
            }
            glsl.insert(body + std::string("void main()\n{\n").size(), gather + ");\n");
            glsl.replace(at, decl.size(), elements + type + " " + name + "[" + std::to_string(a.count) + "];");
        }
        for (const auto& v : systemValues) {
            const std::string name = compiler.get_name(v.id);
            std::string decl = "layout(location = " + std::to_string(v.location) + ") in " + glslType(v.type) + " " + name + ";";
            size_t at = glsl.find(decl);
            if (at != std::string::npos) glsl.replace(at, decl.size(), "#define " + name + " " + v.expr);
        }
        for (const auto& u : unwritten) {
            const InterfaceVariable& in = out.inputs[u.input];
            if (in.type.arraySize != 0 || in.type.isMatrix()) continue;
            std::string decl = "layout(location = " + std::to_string(u.location) + ") in " + glslType(in.type) + " " + in.name + ";";
            size_t at = glsl.find(decl);
            const bool white = request.defaultUnwrittenInputs && in.semantic.compare(0, 5, "COLOR") == 0;
            if (at != std::string::npos)
                glsl.replace(at, decl.size(), glslType(in.type) + " " + in.name + " = " + glslType(in.type) + (white ? "(1)" : "(0)") +
                                                  ";  // " + in.semantic + ": not written by the previous stage");
        }

        if (request.alphaTest && stage == ShaderStage::Pixel) {
            const char* op = compareOperator(request.alphaTest->func);
            bool hasTarget0 = std::any_of(out.outputs.begin(), out.outputs.end(), [](const auto& o) { return o.location == 0; });
            size_t close = glsl.rfind('}');  // SPIRV-Cross emits main() last
            if (hasTarget0 && close != std::string::npos && request.alphaTest->func != CompareFunc::Always) {
                char ref[64];
                std::snprintf(ref, sizeof ref, "%.9g", static_cast<double>(request.alphaTest->ref));
                std::string test = op ? std::string("    if (!(fxrt_Target0.a ") + op + " " + ref + ")) discard;\n"
                                      : std::string("    discard;\n");  // AlphaFunc = Never
                glsl.insert(close, "    // D3D9 alpha test (GL core has none)\n" + test);
            }
        }
        fixGlslForMesa(glsl);
        out.shader.glsl = std::move(glsl);
    } catch (const std::exception& e) {
        diagnostics.error(where, std::string("SPIRV-Cross: ") + e.what());
        return false;
    }
    patchSpirv(spirv, edits, memberOffsets);
    out.shader.stage = stage;
    out.shader.spirv = std::move(spirv);
    return true;
}

}  // namespace fxrt::detail
