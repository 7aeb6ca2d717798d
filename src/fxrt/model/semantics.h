// fxrt model: the one spelling of a varying or vertex-input semantic.
//
// D3D compares semantics case-insensitively, "TEXCOORD" means "TEXCOORD0", and D3D9's
// interpolation modifiers (`TEXCOORD0_centroid`) name the same varying. The compiler links
// stages and reflects vertex inputs by normalizeSemantic; system values keep their SV_ prefix
// there (it tells SV_Target from COLOR). A mesh stream is matched to a vertex input by
// streamSemantic, which also drops the prefix ("SV_Position" draws from "POSITION").
#pragma once

#include <string>
#include <string_view>

namespace fxrt {

// Upper case, interpolation modifier dropped, index appended: "texcoord_centroid" -> "TEXCOORD0".
std::string normalizeSemantic(std::string_view semantic);

// normalizeSemantic without the SV_ prefix: "SV_Position" -> "POSITION0".
std::string streamSemantic(std::string_view semantic);

}  // namespace fxrt
