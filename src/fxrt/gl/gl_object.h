// fxrt gl: one move-only RAII wrapper for every kind of GL object.
//
// An Object owns one GL name and deletes it through its Device when it dies; the Device
// counts live objects per kind (Device::liveObjects), which is how a host proves that a
// reload does not leak, and tells the state cache to forget a deleted name (GL reuses
// names, so a stale "already bound" entry would skip a needed bind).
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>

namespace fxrt::gl {

class Device;

enum class ObjectKind : uint8_t { Buffer, Texture, Sampler, Framebuffer, VertexArray, Shader, Program, Query };
inline constexpr uint32_t kObjectKindCount = 8;
std::string_view toString(ObjectKind kind);

class Object {
public:
    Object() = default;
    // Adopts `name` (already created); counts it live.
    Object(Device& device, ObjectKind kind, uint32_t name);
    ~Object() { reset(); }
    Object(Object&& other) noexcept { *this = std::move(other); }
    Object& operator=(Object&& other) noexcept;
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    uint32_t name() const { return m_name; }
    ObjectKind kind() const { return m_kind; }
    explicit operator bool() const { return m_name != 0; }
    void reset();  // deletes the GL object now
    // Gives the name up without deleting it (no longer counted by its Device): how a program
    // linked on a worker's shared context is handed to the render context's Device.
    uint32_t release();

private:
    Device* m_device = nullptr;
    uint32_t m_name = 0;
    ObjectKind m_kind = ObjectKind::Buffer;
};

}  // namespace fxrt::gl
