#include "samples/browser/parameter_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace fxrt::samples {

namespace {

std::string annotationText(const ParameterDesc& p, const char* name) {
    const Annotation* a = findAnnotation(p.annotations, name);
    return a && a->value.type.base == BaseType::String ? a->value.text : std::string();
}

std::optional<float> annotationNumber(const ParameterDesc& p, const char* name) {
    const Annotation* a = findAnnotation(p.annotations, name);
    if (!a || a->value.numbers.empty()) return std::nullopt;
    return float(a->value.numbers[0]);
}

bool isColour(const ParameterDesc& p) {
    return equalsIgnoreCase(annotationText(p, "UIWidget"), "Color") ||
           equalsIgnoreCase(annotationText(p, "UIWidget"), "Colour") ||
           equalsIgnoreCase(annotationText(p, "SasUiControl"), "ColorPicker");
}

void drawReadOnly(const ParameterDesc& p, const Value& value, const std::string& label) {
    ImGui::TextDisabled("%s", label.c_str());
    const uint32_t columns = std::max<uint32_t>(1, p.type.columns);
    std::string row;
    for (size_t i = 0; i < value.numbers.size(); ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%8.3f", value.numbers[i]);
        row += buf;
        if ((i + 1) % columns == 0 || i + 1 == value.numbers.size()) {
            ImGui::TextDisabled("  %s", row.c_str());
            row.clear();
        }
    }
}

}  // namespace

void drawParameterPanel(LiveEffect& live) {
    gl::Effect* effect = live.effect();
    if (!effect) {
        ImGui::TextDisabled("no effect loaded yet");
        return;
    }
    std::vector<std::string> bound = effect->boundSemanticParameters();
    const EffectDesc& desc = effect->desc();
    bool anyHostBound = false;

    for (uint32_t i = 0; i < desc.parameters.size(); ++i) {
        const ParameterDesc& p = desc.parameters[i];
        if (!p.type.isNumeric() || p.type.arraySize > 0) continue;
        if (equalsIgnoreCase(annotationText(p, "UIWidget"), "None")) continue;
        const bool hostBound = std::find(bound.begin(), bound.end(), p.name) != bound.end();
        if (hostBound) {
            anyHostBound = true;
            continue;  // listed read-only below
        }
        gl::ParameterHandle handle = effect->parameter(p.name);
        std::optional<Value> value = effect->get(handle);
        if (!handle || !value) continue;
        std::string label = annotationText(p, "UIName");
        if (label.empty()) label = p.name;
        ImGui::PushID(int(i));
        if (p.type.isMatrix()) {
            drawReadOnly(p, *value, label + " (matrix)");
            ImGui::PopID();
            continue;
        }

        std::vector<float> v(value->numbers.begin(), value->numbers.end());
        const int n = int(v.size());
        bool changed = false;
        const std::optional<float> lo = annotationNumber(p, "UIMin"), hi = annotationNumber(p, "UIMax");
        const float step = annotationNumber(p, "UIStep").value_or(lo && hi ? (*hi - *lo) / 100.0f : 0.01f);
        if (p.type.base == BaseType::Bool && n == 1) {
            bool b = v[0] != 0.0f;
            if (ImGui::Checkbox(label.c_str(), &b)) {
                v[0] = b ? 1.0f : 0.0f;
                changed = true;
            }
        } else if (p.type.base == BaseType::Int || p.type.base == BaseType::UInt) {
            std::vector<int> iv(v.begin(), v.end());
            if (lo && hi) changed = ImGui::SliderScalarN(label.c_str(), ImGuiDataType_S32, iv.data(), n, &*lo, &*hi);
            else changed = ImGui::DragScalarN(label.c_str(), ImGuiDataType_S32, iv.data(), n, std::max(step, 1.0f));
            if (changed) v.assign(iv.begin(), iv.end());
        } else if (isColour(p) && n == 3) {
            changed = ImGui::ColorEdit3(label.c_str(), v.data(), ImGuiColorEditFlags_Float);
        } else if (isColour(p) && n == 4) {
            changed = ImGui::ColorEdit4(label.c_str(), v.data(), ImGuiColorEditFlags_Float | ImGuiColorEditFlags_AlphaBar);
        } else if (lo && hi) {
            float mn = *lo, mx = *hi;
            changed = ImGui::SliderScalarN(label.c_str(), ImGuiDataType_Float, v.data(), n, &mn, &mx, "%.3f");
        } else {
            changed = ImGui::DragScalarN(label.c_str(), ImGuiDataType_Float, v.data(), n, step, nullptr, nullptr, "%.3f");
        }
        if (ImGui::IsItemHovered() && !p.semantic.empty()) ImGui::SetTooltip("%s : %s", p.name.c_str(), p.semantic.c_str());
        if (changed) live.setOverride(p.name, v);
        if (live.hasOverride(p.name)) {
            ImGui::SameLine();
            if (ImGui::SmallButton("reset")) live.clearOverride(p.name);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to the file's default");
        }
        ImGui::PopID();
    }

    if (anyHostBound && ImGui::CollapsingHeader("Bound by the host (read-only)")) {
        for (const ParameterDesc& p : desc.parameters) {
            if (std::find(bound.begin(), bound.end(), p.name) == bound.end()) continue;
            std::optional<Value> value = effect->get(effect->parameter(p.name));
            if (value) drawReadOnly(p, *value, p.name + " : " + p.semantic);
        }
    }
}

}  // namespace fxrt::samples
