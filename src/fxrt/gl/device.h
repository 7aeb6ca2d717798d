// fxrt gl: the GL device, root of the runtime for one current GL 4.5 context.
//
// Owns the function table, the state cache (the only writer of GL state), live-object
// counters per ObjectKind, the shared error texture (magenta/black checker) and the
// debug-mode message sink. Effects, meshes and host targets refer to their Device and
// must die before it. create() sets the D3D conventions once: glClipControl(GL_UPPER_LEFT,
// GL_ZERO_TO_ONE), seamless cube maps, and glFrontFace per pipeline_state.h.
// Failures (GL < 4.5, missing entry points) are returned as Diagnostics.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

#include "fxrt/core/diagnostic.h"
#include "fxrt/gl/gl_functions.h"
#include "fxrt/model/enums.h"
#include "fxrt/gl/gl_object.h"
#include "fxrt/gl/state_cache.h"

namespace fxrt::gl {

class HostTarget;

struct DeviceResult {
    std::unique_ptr<class Device> device;  // nullptr on failure
    Diagnostics diagnostics;
};

class Device {
public:
    // The context must be current. Pass the context's getProcAddress.
    static DeviceResult create(const ProcLoader& loader);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    const Functions& functions() const { return m_gl; }
    StateCache& state() { return m_state; }

    // Live GL objects created through fxrt, per kind and in total (leak checks).
    uint64_t liveObjects(ObjectKind kind) const { return m_live[size_t(kind)]; }
    uint64_t liveObjects() const;

    // Debug mode: after every Pass::apply / draw, GL errors (glGetError) and KHR_debug
    // messages (errors, undefined behaviour) become Diagnostics naming the pass.
    void setDebug(bool enabled);
    bool debug() const { return m_debug; }
    // Collects pending GL errors/debug messages as diagnostics prefixed by `where`.
    // Returns false when there were errors.
    bool checkErrors(const std::string& where, Diagnostics& out);

    // The framebuffer a pass with no targets draws to when the FrameContext names no
    // HostTarget: framebuffer 0 of the context (OSMesa, windows) of this size.
    void setDefaultFramebufferSize(uint32_t width, uint32_t height);
    uint32_t defaultFramebufferWidth() const { return m_defaultWidth; }
    uint32_t defaultFramebufferHeight() const { return m_defaultHeight; }

    // The shared 2D magenta/black checker used for textures that fail to load.
    GLuint errorTexture2D() const { return m_errorTexture2D.name(); }
    GLuint errorTextureCube() const { return m_errorTextureCube.name(); }
    // The checker for a sampler of `kind` (2D, cube, 2D array or 3D).
    GLuint errorTexture(TextureKind kind) const {
        switch (kind) {
            case TextureKind::TextureCube: return m_errorTextureCube.name();
            case TextureKind::Texture2DArray: return m_errorTexture2DArray.name();
            case TextureKind::Texture3D: return m_errorTexture3D.name();
            default: return m_errorTexture2D.name();
        }
    }

    // The full-screen quad SAS `Draw=Buffer` passes draw (a triangle covering clip space:
    // POSITION, NORMAL, TEXCOORD0 with (0,0) at the top left, COLOR0, TANGENT0, BINORMAL0).
    const class Mesh& bufferQuad();
    // The same triangle with POSITION in pixels of a `size` viewport (x right, y down, the
    // top-left corner at 0,0): what post-processing hosts that map positions through the
    // viewport size draw (CompiledPass::ScreenSpace::Pixels). Kept until the size changes.
    const class Mesh& pixelQuad(uint32_t width, uint32_t height);
    // The quad for a pass with an int/uint texture-coordinate input (Pass::readsIntegerTexcoords):
    // two triangles inside the viewport (makeFullscreenQuad) whose integer TEXCOORDs are texel
    // coordinates of a `target`-sized target, floor(uv * size), 0..width and 0..height as the
    // DXSDK GPUSpectrogram host feeds `uint2 tex : TEXTURE0`. POSITION in clip space, or in
    // pixels of `viewport` when `inPixels` (as pixelQuad). The last few are kept.
    const class Mesh& texelQuad(glm::uvec2 target, bool inPixels, glm::uvec2 viewport);
    // Copies a 2D texture's level 0 (`width` x `height`) into `framebuffer`'s colour
    // attachments, scaled to `destination` with linear filtering (the scene a post-process
    // effect reads, from an image).
    void blitTexture(GLuint texture, uint32_t width, uint32_t height, GLuint framebuffer, uint32_t destWidth,
                     uint32_t destHeight);
    // Copies `source` to framebuffer 0 with one vertical flip (windows show bottom-up).
    void presentToDefaultFramebuffer(const HostTarget& source, uint32_t width, uint32_t height);

    // Object creation (used by the runtime's classes); counted, deleted by Object.
    Object createBuffer();
    Object createTexture(GLenum target);
    Object createSampler();
    Object createFramebuffer();
    Object createVertexArray();
    Object createQuery();  // a query name (timer or pipeline statistics: its first glBeginQuery decides)

    // Called by Object.
    void objectCreated(ObjectKind kind) { ++m_live[size_t(kind)]; }
    void destroyObject(ObjectKind kind, uint32_t name);
    void objectReleased(ObjectKind kind, uint32_t name);  // Object::release: not deleted, no longer counted

    // GL_KHR_parallel_shader_compile (or the ARB one): lets the driver compile and link on its
    // own threads (glMaxShaderCompilerThreadsKHR(0xFFFFFFFF)). False when the driver has
    // neither; nothing changes then.
    bool enableParallelShaderCompile();
    bool hasParallelShaderCompile() const { return m_maxShaderCompilerThreads != nullptr; }

    struct DebugSink;  // internal: KHR_debug message buffer

    // Interned vertex-layout ids (VAO cache keys shared by meshes and passes).
    uint32_t internLayout(const std::string& signature);

    // Linked programs shared between effects whose passes link the same GLSL with the same
    // bindings (`key`: the stages' sources, block bindings, sampler units). A hot reload that
    // left a pass's shaders unchanged then costs no GL compile or link, and llvmpipe keeps
    // the program's JIT-compiled variants. An entry lives as long as a pass uses it.
    std::shared_ptr<Object> sharedProgram(const std::string& key);  // null when none is alive
    void shareProgram(const std::string& key, const std::shared_ptr<Object>& program);

private:
    Device();
    Functions m_gl;
    StateCache m_state;
    std::array<uint64_t, kObjectKindCount> m_live{};
    bool m_debug = false;
    uint32_t m_defaultWidth = 0, m_defaultHeight = 0;
    Object m_errorTexture2D, m_errorTextureCube, m_errorTexture2DArray, m_errorTexture3D;
    std::unique_ptr<DebugSink> m_debugSink;
    std::unique_ptr<struct LayoutRegistry> m_layouts;
    std::unordered_map<std::string, std::weak_ptr<Object>> m_programs;
    void (*m_maxShaderCompilerThreads)(GLuint) = nullptr;
    Object m_blitReadFramebuffer;
    struct TexelQuad {
        glm::uvec2 target, viewport;
        bool inPixels;
        std::unique_ptr<class Mesh> mesh;
    };
    std::vector<TexelQuad> m_texelQuads;
    std::unique_ptr<class Mesh> m_pixelQuad;
    uint32_t m_pixelQuadWidth = 0, m_pixelQuadHeight = 0;
    std::unique_ptr<class Mesh> m_bufferQuad;  // last: its objects go back before the counters
};

}  // namespace fxrt::gl
