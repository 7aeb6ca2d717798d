// fxrt model: the typed form of "what the host sets this parameter to" (model/host_semantics.h
// reads it from a semantic, a name or a macro naming the parameter; the loader stores it in
// ParameterDesc::hostBinding).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fxrt {

enum class HostValue : uint8_t {
    World, View, Projection, WorldView, ViewProjection, WorldViewProjection,
    ParaboloidBasis,
    CameraPosition, CameraDirection, CameraNear, CameraFar,
    Time, ElapsedTime, ViewportSize,
    TexelSize,  // 1/width, 1/height of the target: one pixel in texture coordinates
    HalfTexelSize,  // 0.5/width, 0.5/height: D3D9's half-pixel offset to texel centres
    LightDirection, LightPosition, LightColor,
};
enum class MatrixVariant : uint8_t { Plain, Inverse, Transpose, InverseTranspose };
// Macro: an object-like #define names the parameter, or some of its components, by a host
// name (`float4 AOParameters1; #define ViewportSize AOParameters1.xy`, DigitalRune).
enum class HostBindingSource : uint8_t { Semantic, Name, Macro };

struct HostBinding {
    HostValue value = HostValue::World;
    MatrixVariant variant = MatrixVariant::Plain;
    HostBindingSource source = HostBindingSource::Semantic;
    // The components the host sets when the value is packed into part of a vector (.xy of a
    // float4): the others keep their default or preview value. componentCount 0: all of it.
    uint8_t firstComponent = 0;
    uint8_t componentCount = 0;
    std::string macro;  // source Macro: the #define's name ("ViewportSize"), for tools and messages
    bool wholeParameter() const { return componentCount == 0; }
    friend bool operator==(const HostBinding&, const HostBinding&) = default;
};

// An object-like #define of an effect as the preprocessor read it, its body as tokens:
// `#define ViewportSize Parameters0.xy` is {"ViewportSize", {"Parameters0", ".", "xy"}}.
struct ObjectMacro {
    std::string name;
    std::vector<std::string> body;
};

}  // namespace fxrt
