// basic_lit.fx: the smallest useful fxrt effect — one Lambert-lit pass with a tint.
//
// Used by tests (parameters with defaults and UI annotations, one technique, one pass
// drawing to the host's framebuffer) and as the starting point for new effects. Meshes
// from fxrt::scene wind counter-clockwise seen from outside; with a right-handed GLM
// camera that is counter-clockwise on screen, so the pass culls CW (the back faces).
#include "include/fxrt_common.fxh"

float4 Tint <
    string UIName = "Tint";
    string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = {1.0, 0.5, 0.2, 1.0};

float SpecularPower <
    string UIName = "Specular power";
    string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 128.0; float UIStep = 1.0;
> = 32.0;

float SpecularIntensity <
    string UIName = "Specular intensity";
    string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.25;

struct BASIC_VS_OUTPUT
{
    float4 position : POSITION;
    float4 color    : COLOR0;
    float3 normal   : TEXCOORD0;
    float3 eye      : TEXCOORD1;  // world space, from the surface to the camera
};

BASIC_VS_OUTPUT BasicVS(FxrtVertex IN)
{
    BASIC_VS_OUTPUT OUT;
    float4 worldPosition = mul(float4(IN.position, 1.0), World);
    OUT.position = mul(float4(IN.position, 1.0), WorldViewProjection);
    OUT.color = IN.color;
    OUT.normal = fxrtWorldNormal(IN.normal);
    OUT.eye = CameraPosition - worldPosition.xyz;
    return OUT;
}

float4 BasicPS(BASIC_VS_OUTPUT IN) : COLOR0
{
    float4 shaded = fxrtShade(IN.color * Tint, IN.normal);
    float3 h = normalize(normalize(IN.eye) + normalize(LightDirection));
    float specular = pow(saturate(dot(normalize(IN.normal), h)), SpecularPower) * SpecularIntensity;
    return float4(shaded.rgb + LightColor * specular, shaded.a);
}

technique Main
{
    pass P0
    {
        VertexShader = compile vs_3_0 BasicVS();
        PixelShader = compile ps_3_0 BasicPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
    }
}
