#include "fxrt/model/effect_desc.h"

#include <algorithm>

namespace fxrt {

bool ValueType::isNumeric() const {
    switch (base) {
        case BaseType::Bool: case BaseType::Int: case BaseType::UInt:
        case BaseType::Half: case BaseType::Float: case BaseType::Double:
            return true;
        default:
            return false;
    }
}

uint32_t ValueType::componentCount() const {
    return uint32_t(rows) * uint32_t(columns) * std::max<uint32_t>(arraySize, 1);
}

const ShaderDesc* PassDesc::shader(ShaderStage stage) const {
    for (const auto& s : shaders)
        if (s.stage == stage) return &s;
    return nullptr;
}

template <class T>
static uint32_t findByName(const std::vector<T>& items, std::string_view name) {
    for (size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return static_cast<uint32_t>(i);
    return kNoIndex;
}

uint32_t EffectDesc::findParameter(std::string_view name) const { return findByName(parameters, name); }
uint32_t EffectDesc::findTexture(std::string_view name) const { return findByName(textures, name); }
uint32_t EffectDesc::findSampler(std::string_view name) const { return findByName(samplers, name); }
uint32_t EffectDesc::findTechnique(std::string_view name) const { return findByName(techniques, name); }

const Annotation* findAnnotation(const std::vector<Annotation>& annotations, std::string_view name) {
    for (const auto& a : annotations)
        if (equalsIgnoreCase(a.name, name)) return &a;
    return nullptr;
}

}  // namespace fxrt
