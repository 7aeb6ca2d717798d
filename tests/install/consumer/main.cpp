// Uses the installed fxrt package the way an application would: build a tiny effect through
// the pipeline (load, compile, GL create), run it on a headless OSMesa context, read the
// frame back and check it.
// Exit 0 only when every stage succeeded and the drawn colour is where it should be.
#include <cstdio>

#include <fxrt/context/graphics_context.h>
#include <fxrt/gl/device.h>
#include <fxrt/gl/effect.h>
#include <fxrt/gl/host_target.h>
#include <fxrt/gl/mesh.h>
#include <fxrt/pipeline/build_effect.h>
#include <fxrt/scene/primitives.h>
#include <fxrt/scene/transforms.h>

static const char* kEffect = R"(
float4x4 WorldViewProjection : WORLDVIEWPROJECTION;
float4 Tint = {1, 0, 0, 1};
float4 VS(float3 p : POSITION) : POSITION { return mul(float4(p, 1), WorldViewProjection); }
float4 PS() : COLOR0 { return Tint; }
technique Main { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
)";

static bool report(const fxrt::Diagnostics& diagnostics) {
    for (const auto& d : diagnostics.items()) std::fprintf(stderr, "%s\n", fxrt::formatGcc(d).c_str());
    return !diagnostics.hasErrors();
}

int main() {
    fxrt::ContextResult context = fxrt::createHeadlessContext(fxrt::ContextKind::OSMesa, 32, 32);
    if (!report(context.diagnostics) || !context.context) return 1;
    fxrt::GraphicsContext* ctx = context.context.get();
    fxrt::gl::DeviceResult device = fxrt::gl::Device::create([ctx](const char* n) { return ctx->getProcAddress(n); });
    if (!report(device.diagnostics) || !device.device) return 1;
    int status = 1;
    {
        fxrt::MemoryFileSystem files;
        files.set("consumer.fx", kEffect);
        fxrt::BuildOptions options;
        options.load.fileSystem = &files;
        fxrt::BuildResult effect = fxrt::buildEffect("consumer.fx", options, device.device.get());
        if (!report(effect.diagnostics) || !effect.succeeded()) return 1;
        fxrt::gl::Technique* technique = effect.effect->findTechnique("Main");
        if (!technique) return 1;
        fxrt::gl::Mesh mesh = fxrt::gl::Mesh::create(*device.device, fxrt::makeUvSphere(fxrt::SphereOptions{}));
        fxrt::gl::HostTarget target = fxrt::gl::HostTarget::create(*device.device, 32, 32);
        fxrt::gl::FrameContext frame;
        frame.view = fxrt::lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
        frame.projection = fxrt::perspectiveD3D(0.8f, 1.0f, 0.1f, 10.0f);
        frame.target = &target;
        target.clear({0, 0, 0, 1});
        technique->pass(0).apply(frame);
        technique->pass(0).draw(mesh);
        report(effect.effect->takeDiagnostics());
        const std::vector<uint8_t> pixels = target.readRgba8();
        const uint8_t* centre = &pixels[(16 * 32 + 16) * 4];
        const uint8_t* corner = &pixels[0];
        std::printf("consumer: %s; centre pixel %u,%u,%u corner %u,%u,%u (%s)\n", ctx->renderer().c_str(), centre[0],
                    centre[1], centre[2], corner[0], corner[1], corner[2], fxrt::compilerVersionString().c_str());
        status = (centre[0] > 200 && centre[1] < 30 && centre[2] < 30 && corner[0] < 30) ? 0 : 1;
    }
    device.device.reset();
    return status;
}
