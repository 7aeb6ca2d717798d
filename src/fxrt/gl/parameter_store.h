// fxrt gl (internal to Effect): parameter values and the uniform buffers they live in.
//
// Each parameter keeps its value as 32-bit words in HLSL order (row-major for matrices);
// set() type-checks, compares with the stored value and, when it changed, scatters it into
// the CPU shadow of its block at the std140 offsets/strides reflection gave (row_major or
// column_major storage), widening the block's dirty range. commit() uploads dirty ranges:
// a repeated frame uploads nothing. Type errors return a message instead of writing.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fxrt/compile/compiled_effect.h"
#include "fxrt/gl/gl_functions.h"
#include "fxrt/gl/gl_object.h"

namespace fxrt::gl {

class Device;

class ParameterStore {
public:
    enum class Source : uint8_t { Float, Int };

    // Creates one buffer per block and stores every default value.
    void init(Device& device, const CompiledEffect& compiled);

    // Empty string on success; else why nothing was written.
    std::string set(uint32_t parameter, Source source, std::span<const uint32_t> words);
    std::optional<Value> get(uint32_t parameter) const;
    std::span<const uint32_t> words(uint32_t parameter) const { return m_values[parameter]; }

    // Uploads the dirty byte range of every block.
    void commit();
    uint32_t blockCount() const { return uint32_t(m_blocks.size()); }
    GLuint buffer(uint32_t block) const { return m_blocks[block].buffer.name(); }
    uint32_t blockSize(uint32_t block) const { return uint32_t(m_blocks[block].shadow.size()); }
    uint32_t blockBinding(uint32_t block) const { return m_blocks[block].binding; }

private:
    void scatter(uint32_t parameter);

    struct Block {
        std::vector<uint8_t> shadow;
        Object buffer;
        uint32_t binding = 0;
        uint32_t dirtyBegin = UINT32_MAX, dirtyEnd = 0;
    };
    struct Placement {
        uint32_t block = kNoIndex;
        const BlockMember* member = nullptr;
    };
    Device* m_device = nullptr;
    const EffectDesc* m_desc = nullptr;
    std::vector<Block> m_blocks;
    std::vector<std::vector<Placement>> m_placements;  // per parameter (a cbuffer may repeat it)
    std::vector<std::vector<uint32_t>> m_values;       // per parameter
};

}  // namespace fxrt::gl
