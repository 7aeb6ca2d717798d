#include "fxrt/gl/gl_object.h"

#include "fxrt/gl/device.h"

namespace fxrt::gl {

std::string_view toString(ObjectKind kind) {
    switch (kind) {
        case ObjectKind::Buffer: return "Buffer";
        case ObjectKind::Texture: return "Texture";
        case ObjectKind::Sampler: return "Sampler";
        case ObjectKind::Framebuffer: return "Framebuffer";
        case ObjectKind::VertexArray: return "VertexArray";
        case ObjectKind::Shader: return "Shader";
        case ObjectKind::Program: return "Program";
        case ObjectKind::Query: return "Query";
    }
    return "?";
}

Object::Object(Device& device, ObjectKind kind, uint32_t name) : m_device(&device), m_name(name), m_kind(kind) {
    if (m_name) m_device->objectCreated(kind);
}

Object& Object::operator=(Object&& other) noexcept {
    if (this != &other) {
        reset();
        m_device = std::exchange(other.m_device, nullptr);
        m_name = std::exchange(other.m_name, 0);
        m_kind = other.m_kind;
    }
    return *this;
}

uint32_t Object::release() {
    const uint32_t name = m_name;
    if (m_name && m_device) m_device->objectReleased(m_kind, m_name);
    m_name = 0;
    m_device = nullptr;
    return name;
}

void Object::reset() {
    if (m_name && m_device) m_device->destroyObject(m_kind, m_name);
    m_name = 0;
    m_device = nullptr;
}

}  // namespace fxrt::gl
