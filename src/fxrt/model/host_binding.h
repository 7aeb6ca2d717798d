// fxrt model: the typed form of "what the host sets this parameter to" (model/host_semantics.h
// reads it from a semantic or a name; the loader stores it in ParameterDesc::hostBinding).
#pragma once

#include <cstdint>

namespace fxrt {

enum class HostValue : uint8_t {
    World, View, Projection, WorldView, ViewProjection, WorldViewProjection,
    ParaboloidBasis,
    CameraPosition, CameraDirection, CameraNear, CameraFar,
    Time, ElapsedTime, ViewportSize,
    TexelSize,  // 1/width, 1/height of the target: one pixel in texture coordinates
    LightDirection, LightPosition, LightColor,
};
enum class MatrixVariant : uint8_t { Plain, Inverse, Transpose, InverseTranspose };
enum class HostBindingSource : uint8_t { Semantic, Name };

struct HostBinding {
    HostValue value = HostValue::World;
    MatrixVariant variant = MatrixVariant::Plain;
    HostBindingSource source = HostBindingSource::Semantic;
    friend bool operator==(const HostBinding&, const HostBinding&) = default;
};

}  // namespace fxrt
