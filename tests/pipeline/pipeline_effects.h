// Small effects for the pipeline tests, each failing (or not) at a known stage and line.
#pragma once

namespace fxrt::test {

// Draws red; compiles and links everywhere.
inline constexpr const char* kRedEffect =
    "float4 PS() : COLOR0 { return float4(1, 0, 0, 1); }\n"
    "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
    "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";

// Parses; its HLSL names an undeclared identifier on line 3.
inline constexpr const char* kHlslErrorOnLine3 =
    "float4 PS() : COLOR0\n{\n    return undeclaredThing;\n}\n"
    "float4 VS(float3 p : POSITION) : POSITION { return float4(p, 1); }\n"
    "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";

}  // namespace fxrt::test
