// The consumer's effect tests (fxrt_add_effect_tests in ../CMakeLists.txt): one colour over
// the whole frame, COLOR defined by the manifest.
#ifndef COLOR
#define COLOR float4(1, 0, 0, 1)
#endif
float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }
float4 PS() : COLOR0 { return COLOR; }
technique Main { pass P { CullMode = None; VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
