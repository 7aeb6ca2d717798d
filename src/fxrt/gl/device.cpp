#include "fxrt/gl/device.h"

#include <fmt/format.h>

#include <cstring>
#include <map>

#include "fxrt/gl/host_target.h"
#include "fxrt/gl/mesh.h"
#include "fxrt/scene/primitives.h"

namespace fxrt::gl {

struct LayoutRegistry {
    std::map<std::string, uint32_t> ids;
};

// KHR_debug messages land here (synchronous output: same thread, during the call).
struct Device::DebugSink {
    std::vector<std::string> messages;
};

namespace {

void APIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                               const GLchar* message, const void* user) {
    if (type != GL_DEBUG_TYPE_ERROR && type != GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR &&
        severity != GL_DEBUG_SEVERITY_HIGH)
        return;
    auto* sink = static_cast<Device::DebugSink*>(const_cast<void*>(user));
    if (sink->messages.size() < 64) sink->messages.emplace_back(message, length > 0 ? size_t(length) : std::strlen(message));
}

const char* errorName(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    }
    return "GL error";
}

}  // namespace

DeviceResult Device::create(const ProcLoader& loader) {
    DeviceResult result;
    std::unique_ptr<Device> device(new Device());
    const auto missing = device->m_gl.load(loader);
    if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        result.diagnostics.error({}, "GL: the context lacks OpenGL 4.5 entry points: " + list);
        return result;
    }
    const Functions& gl = device->m_gl;
    GLint major = 0, minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45) {
        result.diagnostics.error({}, fmt::format("GL: OpenGL 4.5 is required, the context is {}.{}", major, minor));
        return result;
    }
    // Optional: GL_KHR_parallel_shader_compile / GL_ARB_parallel_shader_compile.
    {
        GLint count = 0;
        gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
        bool khr = false, arb = false;
        for (GLint i = 0; i < count; ++i) {
            const char* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i)));
            if (!e) continue;
            khr = khr || std::strcmp(e, "GL_KHR_parallel_shader_compile") == 0;
            arb = arb || std::strcmp(e, "GL_ARB_parallel_shader_compile") == 0;
        }
        using MaxThreads = void (*)(GLuint);
        if (khr) device->m_maxShaderCompilerThreads = reinterpret_cast<MaxThreads>(loader("glMaxShaderCompilerThreadsKHR"));
        if (!device->m_maxShaderCompilerThreads && arb)
            device->m_maxShaderCompilerThreads = reinterpret_cast<MaxThreads>(loader("glMaxShaderCompilerThreadsARB"));
    }
    // D3D conventions, once for the context's life (see pipeline_state.h and frame_context.h).
    gl.ClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    GLint viewport[4] = {0, 0, 0, 0};
    gl.GetIntegerv(GL_VIEWPORT, viewport);
    device->m_defaultWidth = uint32_t(viewport[2]);
    device->m_defaultHeight = uint32_t(viewport[3]);
    device->m_debugSink = std::make_unique<DebugSink>();
    device->m_layouts = std::make_unique<LayoutRegistry>();

    // The error texture: 8x8 magenta/black checker of 4x4 texel squares, 2D and cube.
    std::vector<uint8_t> checker(8 * 8 * 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool magenta = ((x / 4) + (y / 4)) % 2 == 0;
            uint8_t* p = &checker[(y * 8 + x) * 4];
            p[0] = magenta ? 255 : 0; p[1] = 0; p[2] = magenta ? 255 : 0; p[3] = 255;
        }
    device->m_errorTexture2D = device->createTexture(GL_TEXTURE_2D);
    gl.TextureStorage2D(device->m_errorTexture2D.name(), 1, GL_RGBA8, 8, 8);
    gl.TextureSubImage2D(device->m_errorTexture2D.name(), 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
    device->m_errorTextureCube = device->createTexture(GL_TEXTURE_CUBE_MAP);
    gl.TextureStorage2D(device->m_errorTextureCube.name(), 1, GL_RGBA8, 8, 8);
    for (int face = 0; face < 6; ++face)
        gl.TextureSubImage3D(device->m_errorTextureCube.name(), 0, 0, 0, face, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
    // 2D arrays and volumes too: a missing array or 3D texture shows the checker, not the black
    // of an incomplete texture.
    device->m_errorTexture2DArray = device->createTexture(GL_TEXTURE_2D_ARRAY);
    gl.TextureStorage3D(device->m_errorTexture2DArray.name(), 1, GL_RGBA8, 8, 8, 1);
    gl.TextureSubImage3D(device->m_errorTexture2DArray.name(), 0, 0, 0, 0, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
    device->m_errorTexture3D = device->createTexture(GL_TEXTURE_3D);
    gl.TextureStorage3D(device->m_errorTexture3D.name(), 1, GL_RGBA8, 8, 8, 1);
    gl.TextureSubImage3D(device->m_errorTexture3D.name(), 0, 0, 0, 0, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, checker.data());
    for (GLuint t : {device->m_errorTexture2D.name(), device->m_errorTextureCube.name(), device->m_errorTexture2DArray.name(),
                     device->m_errorTexture3D.name()}) {
        gl.TextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
        result.diagnostics.error({}, std::string("GL: device setup failed with ") + errorName(e));
        return result;
    }
    result.device = std::move(device);
    return result;
}

Device::Device() : m_state(m_gl) {}

Device::~Device() {
    if (m_debug) m_gl.DebugMessageCallback(nullptr, nullptr);
    m_bufferQuad.reset();
    m_texelQuads.clear();
    m_blitReadFramebuffer.reset();
    m_errorTexture2D.reset();
    m_errorTextureCube.reset();
    m_errorTexture2DArray.reset();
    m_errorTexture3D.reset();
}

uint64_t Device::liveObjects() const {
    uint64_t n = 0;
    for (auto v : m_live) n += v;
    return n;
}

void Device::setDebug(bool enabled) {
    if (enabled == m_debug) return;
    m_debug = enabled;
    if (enabled) {
        m_gl.Enable(GL_DEBUG_OUTPUT);
        m_gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        m_gl.DebugMessageCallback(onDebugMessage, m_debugSink.get());
    } else {
        m_gl.DebugMessageCallback(nullptr, nullptr);
        m_gl.Disable(GL_DEBUG_OUTPUT);
    }
}

bool Device::checkErrors(const std::string& where, Diagnostics& out) {
    bool ok = true;
    for (GLenum e = m_gl.GetError(), n = 0; e != GL_NO_ERROR && n < 16; e = m_gl.GetError(), ++n) {
        out.error({}, where + ": " + errorName(e));
        ok = false;
    }
    for (const auto& m : m_debugSink->messages) {
        out.error({}, where + ": GL debug: " + m);
        ok = false;
    }
    m_debugSink->messages.clear();
    return ok;
}

void Device::setDefaultFramebufferSize(uint32_t width, uint32_t height) {
    m_defaultWidth = width;
    m_defaultHeight = height;
}

const Mesh& Device::bufferQuad() {
    if (!m_bufferQuad) m_bufferQuad = std::make_unique<Mesh>(Mesh::create(*this, makeFullscreenTriangle()));
    return *m_bufferQuad;
}

const Mesh& Device::pixelQuad(uint32_t width, uint32_t height) {
    if (!m_pixelQuad || m_pixelQuadWidth != width || m_pixelQuadHeight != height) {
        MeshData triangle = makeFullscreenTriangle();
        for (auto& stream : triangle.streams) {
            if (stream.semantic != "POSITION0") continue;
            for (size_t v = 0; v + 1 < stream.data.size(); v += stream.components) {
                stream.data[v] = (stream.data[v] + 1.0f) * 0.5f * float(width);
                stream.data[v + 1] = (1.0f - stream.data[v + 1]) * 0.5f * float(height);
            }
        }
        m_pixelQuad = std::make_unique<Mesh>(Mesh::create(*this, triangle));
        m_pixelQuadWidth = width;
        m_pixelQuadHeight = height;
    }
    return *m_pixelQuad;
}

const Mesh& Device::texelQuad(glm::uvec2 target, bool inPixels, glm::uvec2 viewport) {
    if (!inPixels) viewport = {0, 0};
    for (const TexelQuad& q : m_texelQuads)
        if (q.target == target && q.inPixels == inPixels && q.viewport == viewport) return *q.mesh;
    MeshData quad = makeFullscreenQuad();
    if (inPixels)
        for (auto& stream : quad.streams) {
            if (stream.semantic != "POSITION0") continue;
            for (size_t v = 0; v + 1 < stream.data.size(); v += stream.components) {
                stream.data[v] = (stream.data[v] + 1.0f) * 0.5f * float(viewport.x);
                stream.data[v + 1] = (1.0f - stream.data[v + 1]) * 0.5f * float(viewport.y);
            }
        }
    // A post-process chain draws targets of a few sizes (full, half, quarter): keep several.
    constexpr size_t kKept = 8;
    if (m_texelQuads.size() >= kKept) m_texelQuads.erase(m_texelQuads.begin());
    m_texelQuads.push_back({target, viewport, inPixels, std::make_unique<Mesh>(Mesh::create(*this, quad, target))});
    return *m_texelQuads.back().mesh;
}

void Device::blitTexture(GLuint texture, uint32_t width, uint32_t height, GLuint framebuffer, uint32_t destWidth,
                         uint32_t destHeight) {
    if (!m_blitReadFramebuffer) m_blitReadFramebuffer = createFramebuffer();
    m_gl.NamedFramebufferTexture(m_blitReadFramebuffer.name(), GL_COLOR_ATTACHMENT0, texture, 0);
    m_gl.NamedFramebufferReadBuffer(m_blitReadFramebuffer.name(), GL_COLOR_ATTACHMENT0);
    m_state.prepareForClear();  // write masks and scissor off: blits obey them
    // Both have row 0 at the top (upper-left origin throughout the runtime): no flip.
    m_gl.BlitNamedFramebuffer(m_blitReadFramebuffer.name(), framebuffer, 0, 0, GLint(width), GLint(height), 0, 0,
                              GLint(destWidth), GLint(destHeight), GL_COLOR_BUFFER_BIT, GL_LINEAR);
    m_gl.NamedFramebufferTexture(m_blitReadFramebuffer.name(), GL_COLOR_ATTACHMENT0, 0, 0);
}

void Device::presentToDefaultFramebuffer(const HostTarget& source, uint32_t width, uint32_t height) {
    m_state.bindDrawFramebuffer(0);
    m_state.prepareForClear();
    const float black[4] = {0, 0, 0, 1};
    m_gl.ClearNamedFramebufferfv(0, GL_COLOR, 0, black);
    // One vertical flip: the runtime's row 0 is the top, a window's row 0 is the bottom.
    m_gl.BlitNamedFramebuffer(source.framebuffer(), 0, 0, 0, GLint(source.width()), GLint(source.height()),
                              0, GLint(height), GLint(width), 0, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

Object Device::createBuffer() { GLuint n = 0; m_gl.CreateBuffers(1, &n); return Object(*this, ObjectKind::Buffer, n); }
Object Device::createTexture(GLenum target) { GLuint n = 0; m_gl.CreateTextures(target, 1, &n); return Object(*this, ObjectKind::Texture, n); }
Object Device::createSampler() { GLuint n = 0; m_gl.CreateSamplers(1, &n); return Object(*this, ObjectKind::Sampler, n); }
Object Device::createFramebuffer() { GLuint n = 0; m_gl.CreateFramebuffers(1, &n); return Object(*this, ObjectKind::Framebuffer, n); }
// glGenQueries, not glCreateQueries: Mesa 22's glCreateQueries refuses the pipeline-statistics
// targets (GL_INVALID_ENUM) that glBeginQuery accepts; a generated name takes its target at
// its first glBeginQuery.
Object Device::createQuery() { GLuint n = 0; m_gl.GenQueries(1, &n); return Object(*this, ObjectKind::Query, n); }
Object Device::createVertexArray() { GLuint n = 0; m_gl.CreateVertexArrays(1, &n); return Object(*this, ObjectKind::VertexArray, n); }

void Device::destroyObject(ObjectKind kind, uint32_t name) {
    switch (kind) {
        case ObjectKind::Buffer: m_state.forgetBuffer(name); m_gl.DeleteBuffers(1, &name); break;
        case ObjectKind::Texture: m_state.forgetTexture(name); m_gl.DeleteTextures(1, &name); break;
        case ObjectKind::Sampler: m_state.forgetSampler(name); m_gl.DeleteSamplers(1, &name); break;
        case ObjectKind::Framebuffer: m_state.forgetFramebuffer(name); m_gl.DeleteFramebuffers(1, &name); break;
        case ObjectKind::VertexArray: m_state.forgetVertexArray(name); m_gl.DeleteVertexArrays(1, &name); break;
        case ObjectKind::Shader: m_gl.DeleteShader(name); break;
        case ObjectKind::Program: m_state.forgetProgram(name); m_gl.DeleteProgram(name); break;
        case ObjectKind::Query: m_gl.DeleteQueries(1, &name); break;
    }
    --m_live[size_t(kind)];
}

void Device::objectReleased(ObjectKind kind, uint32_t name) {
    switch (kind) {
        case ObjectKind::Buffer: m_state.forgetBuffer(name); break;
        case ObjectKind::Texture: m_state.forgetTexture(name); break;
        case ObjectKind::Sampler: m_state.forgetSampler(name); break;
        case ObjectKind::Framebuffer: m_state.forgetFramebuffer(name); break;
        case ObjectKind::VertexArray: m_state.forgetVertexArray(name); break;
        case ObjectKind::Shader: break;
        case ObjectKind::Program: m_state.forgetProgram(name); break;
    }
    --m_live[size_t(kind)];
}

bool Device::enableParallelShaderCompile() {
    if (!m_maxShaderCompilerThreads) return false;
    m_maxShaderCompilerThreads(0xFFFFFFFFu);  // "as many as the implementation likes"
    return true;
}

std::shared_ptr<Object> Device::sharedProgram(const std::string& key) {
    auto it = m_programs.find(key);
    return it == m_programs.end() ? nullptr : it->second.lock();
}

void Device::shareProgram(const std::string& key, const std::shared_ptr<Object>& program) {
    // Forget programs no pass uses any more, so the map does not grow with every reload.
    std::erase_if(m_programs, [](const auto& entry) { return entry.second.expired(); });
    m_programs[key] = program;
}

uint32_t Device::internLayout(const std::string& signature) {
    auto [it, inserted] = m_layouts->ids.try_emplace(signature, uint32_t(m_layouts->ids.size() + 1));
    return it->second;
}

}  // namespace fxrt::gl
