// fxrt scene: per-vertex tangents and binormals for normal mapping.
//
// Normal-mapping effects read TANGENT (and often BINORMAL) beside NORMAL and TEXCOORD0. Meshes
// without them get a tangent frame the way MikkTSpace builds one: each triangle's tangent and
// bitangent from its UV derivatives, accumulated per vertex weighted by the corner angle,
// Gram-Schmidt-orthogonalised against the vertex normal; handedness in TANGENT.w (+1 when
// (N x T) points along the UV bitangent), BINORMAL = (N x T) * w. Debian packages no
// MikkTSpace library, hence this file; it does not split vertices at UV mirror seams, which
// MikkTSpace would.
#pragma once

#include "fxrt/scene/mesh_data.h"

namespace fxrt {

// Adds TANGENT0 (float4) and BINORMAL0 (float3) to a triangle mesh with POSITION0, NORMAL0
// and TEXCOORD0; keeps a TANGENT0 the mesh already has (adding only BINORMAL0). False (mesh
// unchanged) when the mesh lacks those streams or is not a triangle list.
bool addTangentFrame(MeshData& mesh);

}  // namespace fxrt
