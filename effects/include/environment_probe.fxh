// fxrt environment-map probes: measure an environment map without an eye.
//
// Owned by the showcase. A probe technique draws a fullscreen triangle (fxrt::
// makeFullscreenTriangle) into a W x H host target; pixel (u, v) stands for one direction
// in the map's own basis (ParaboloidBasis space): azimuth 2*pi*u, z = 1 - 2v (equal-area,
// so every pixel carries the same solid angle and z = 0, the paraboloid rim, is the
// middle row). The method under test looks the direction up; the pixel stores, as exact
// 8-bit fields the host decodes (see tests/showcase and bench/paraboloid_bench.cpp):
//   ProbeError:     R,G = angular error in 0.1 mrad units (16 bits), against an environment
//                   whose colour is its own world direction (fxrt::makeDirectionSphere);
//                   B = 255 for a hole (the lookup returned nothing: alpha < 0.5), 128
//                   when the lookup blended in an unwritten texel (0.5 <= alpha < 0.999:
//                   a pinhole or crack next to it), 0 when every tap it read was written.
//   ProbeLuminance: R,G = luminance in 1/65535 units (16 bits), for the seam metrics.
// The maps must be float (PARABOLOID_FLOAT etc.) for errors below 8-bit quantisation.
#ifndef FXRT_ENVIRONMENT_PROBE_FXH
#define FXRT_ENVIRONMENT_PROBE_FXH

struct PROBE_VS_OUTPUT
{
    float4 position : POSITION;
    float2 texcoord : TEXCOORD0;
};

PROBE_VS_OUTPUT ProbeVS(FxrtVertex IN)
{
    PROBE_VS_OUTPUT OUT;
    OUT.position = float4(IN.position.xy, 0.0, 1.0);
    OUT.texcoord = IN.texcoord;
    return OUT;
}

// The probe direction of a pixel, in the map's basis.
float3 probeDirection(float2 uv)
{
    float phi = 6.28318530718 * uv.x;
    float z = 1.0 - 2.0 * uv.y;
    float r = sqrt(saturate(1.0 - z * z));
    return float3(r * cos(phi), r * sin(phi), z);
}

// Splits a value in [0, 65535] into two exact 8-bit fields.
float2 split16(float q)
{
    q = clamp(floor(q + 0.5), 0.0, 65535.0);
    float hi = floor(q / 256.0);
    return float2(hi, q - hi * 256.0) / 255.0;
}

float4 encodeProbeError(float4 looked, float3 expectedWorld)
{
    float3 d = looked.rgb * 2.0 - 1.0;
    float len = length(d);
    float3 e = normalize(expectedWorld);
    float err = len > 0.0 ? atan2(length(cross(d / len, e)), dot(d / len, e)) : 3.14159265;
    float hole = looked.a < 0.5 ? 1.0 : looked.a < 0.999 ? 128.0 / 255.0 : 0.0;
    return float4(split16(err * 10000.0), hole, 1.0);
}

float4 encodeProbeLuminance(float4 looked)
{
    float l = dot(looked.rgb, float3(0.2126, 0.7152, 0.0722));
    return float4(split16(saturate(l) * 65535.0), 0.0, 1.0);
}

#endif  // FXRT_ENVIRONMENT_PROBE_FXH
