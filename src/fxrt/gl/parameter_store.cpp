#include "fxrt/gl/parameter_store.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "fxrt/gl/device.h"

namespace fxrt::gl {
namespace {

uint32_t floatBits(float f) { uint32_t u; std::memcpy(&u, &f, 4); return u; }
float bitsFloat(uint32_t u) { float f; std::memcpy(&f, &u, 4); return f; }

bool isFloatLike(BaseType b) { return b == BaseType::Float || b == BaseType::Half; }
bool isIntLike(BaseType b) { return b == BaseType::Int || b == BaseType::UInt || b == BaseType::Bool; }

std::string typeName(const ValueType& t) {
    std::string s(toString(t.base));
    if (t.rows > 1) s += fmt::format("{}x{}", t.rows, t.columns);
    else if (t.columns > 1) s += fmt::format("{}", t.columns);
    if (t.arraySize) s += fmt::format("[{}]", t.arraySize);
    return s;
}

}  // namespace

namespace {
// An int/uint default as the 32 bits D3D stores: values past INT_MAX (a D3DCOLOR written
// as 0xFF808080 is 4.28e9) keep their low 32 bits, out-of-range values saturate and NaN is
// 0, instead of an undefined double -> int32 conversion (UBSan: CliCorpusRender, AlphaTest.fx).
uint32_t integerBits(double d) {
    if (!(d == d)) return 0;
    return uint32_t(int64_t(std::clamp(d, -2147483648.0, 4294967295.0)));
}
}  // namespace

void ParameterStore::init(Device& device, const CompiledEffect& compiled) {
    m_device = &device;
    m_desc = &compiled.desc;
    const auto& params = compiled.desc.parameters;
    m_values.assign(params.size(), {});
    m_placements.assign(params.size(), {});
    for (size_t i = 0; i < params.size(); ++i) {
        const ParameterDesc& p = params[i];
        if (!p.type.isNumeric()) continue;
        auto& v = m_values[i];
        v.assign(p.type.componentCount(), 0);
        if (p.defaultValue && !p.defaultValue->numbers.empty()) {
            const auto& n = p.defaultValue->numbers;
            for (size_t k = 0; k < v.size(); ++k) {
                const double d = n.size() == 1 ? n[0] : (k < n.size() ? n[k] : 0.0);
                v[k] = isFloatLike(p.type.base) || p.type.base == BaseType::Double
                           ? floatBits(float(d))
                           : p.type.base == BaseType::Bool ? uint32_t(d != 0.0) : integerBits(d);
            }
        }
    }
    m_blocks.clear();
    for (uint32_t b = 0; b < compiled.blocks.size(); ++b) {
        const auto& layout = compiled.blocks[b];
        Block block;
        block.shadow.assign(std::max<uint32_t>(layout.size, 16), 0);
        block.binding = layout.binding;
        block.buffer = device.createBuffer();
        device.functions().NamedBufferData(block.buffer.name(), GLsizeiptr(block.shadow.size()), nullptr, GL_DYNAMIC_DRAW);
        m_blocks.push_back(std::move(block));
        for (const auto& m : layout.members)
            if (m.parameter < params.size()) m_placements[m.parameter].push_back({b, &m});
    }
    for (uint32_t i = 0; i < params.size(); ++i) scatter(i);
    commit();
}

void ParameterStore::scatter(uint32_t parameter) {
    const ValueType& t = m_desc->parameters[parameter].type;
    const auto& v = m_values[parameter];
    if (v.empty()) return;
    for (const Placement& pl : m_placements[parameter]) {
        Block& block = m_blocks[pl.block];
        const BlockMember& m = *pl.member;
        const uint32_t rows = t.rows, cols = t.columns;
        const uint32_t elements = std::max<uint32_t>(t.arraySize, 1);
        const uint32_t matrixStride = m.matrixStride ? m.matrixStride : 16;
        // glslang turns an HLSL floatRxC into a GLSL matrix that is its transpose (HLSL rows
        // are GLSL columns) and mul(v, M) into M_glsl * v. So GLSL row_major storage (the
        // HLSL default packing) holds one HLSL column per matrixStride chunk, column_major
        // storage one HLSL row per chunk. Measured: uploading GLM memory unchanged into the
        // row_major block makes mul(v, M) compute transpose(M_glm) * v.
        const uint32_t elementSize = t.isMatrix() ? (m.rowMajor ? cols : rows) * matrixStride : 16;
        const uint32_t arrayStride = m.arrayStride ? m.arrayStride : elementSize;
        uint32_t lo = UINT32_MAX, hi = 0;
        auto put = [&](uint32_t byteOffset, uint32_t word) {
            if (byteOffset + 4 > block.shadow.size()) return;  // reflection/size mismatch: never overrun
            std::memcpy(&block.shadow[byteOffset], &word, 4);
            lo = std::min(lo, byteOffset);
            hi = std::max(hi, byteOffset + 4);
        };
        for (uint32_t e = 0; e < elements; ++e) {
            const uint32_t base = m.offset + e * (t.arraySize ? arrayStride : 0);
            const uint32_t* src = &v[size_t(e) * rows * cols];
            if (!t.isMatrix()) {
                for (uint32_t c = 0; c < cols; ++c) put(base + 4 * c, src[c]);
            } else if (m.rowMajor) {
                for (uint32_t r = 0; r < rows; ++r)
                    for (uint32_t c = 0; c < cols; ++c) put(base + c * matrixStride + 4 * r, src[r * cols + c]);
            } else {
                for (uint32_t r = 0; r < rows; ++r)
                    for (uint32_t c = 0; c < cols; ++c) put(base + r * matrixStride + 4 * c, src[r * cols + c]);
            }
        }
        if (lo < hi) {
            block.dirtyBegin = std::min(block.dirtyBegin, lo);
            block.dirtyEnd = std::max(block.dirtyEnd, hi);
        }
    }
}

std::string ParameterStore::set(uint32_t parameter, Source source, std::span<const uint32_t> words) {
    const ParameterDesc& p = m_desc->parameters[parameter];
    const ValueType& t = p.type;
    if (!t.isNumeric())
        return fmt::format("parameter '{}' is a {}, not a numeric value", p.name, toString(t.base));
    if (t.base == BaseType::Double)
        return fmt::format("parameter '{}': double parameters are not supported by the GL runtime", p.name);
    if (source == Source::Float && !isFloatLike(t.base))
        return fmt::format("parameter '{}' is {}: set it with integer/bool values, not floats", p.name, typeName(t));
    if (source == Source::Int && !isIntLike(t.base))
        return fmt::format("parameter '{}' is {}: set it with float values, not integers", p.name, typeName(t));
    if (words.size() != t.componentCount())
        return fmt::format("parameter '{}' is {} ({} values), got {} values", p.name, typeName(t), t.componentCount(),
                           words.size());
    auto& v = m_values[parameter];
    bool changed = false;
    for (size_t k = 0; k < words.size(); ++k) {
        uint32_t w = words[k];
        if (t.base == BaseType::Bool) w = w != 0;
        if (v[k] != w) { v[k] = w; changed = true; }
    }
    if (changed) scatter(parameter);
    return {};
}

std::optional<Value> ParameterStore::get(uint32_t parameter) const {
    const ParameterDesc& p = m_desc->parameters[parameter];
    if (!p.type.isNumeric()) return std::nullopt;
    Value value;
    value.type = p.type;
    for (uint32_t w : m_values[parameter])
        value.numbers.push_back(isFloatLike(p.type.base) || p.type.base == BaseType::Double ? double(bitsFloat(w))
                                : p.type.base == BaseType::UInt || p.type.base == BaseType::Bool ? double(w)
                                                                                                : double(int32_t(w)));
    return value;
}

void ParameterStore::commit() {
    for (Block& b : m_blocks) {
        if (b.dirtyBegin >= b.dirtyEnd) continue;
        m_device->functions().NamedBufferSubData(b.buffer.name(), GLintptr(b.dirtyBegin), GLsizeiptr(b.dirtyEnd - b.dirtyBegin),
                                                 b.shadow.data() + b.dirtyBegin);
        b.dirtyBegin = UINT32_MAX;
        b.dirtyEnd = 0;
    }
}

}  // namespace fxrt::gl
