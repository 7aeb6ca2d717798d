#include "samples/browser/live_effect.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "fxrt/gl/program_warmup.h"

namespace fxrt::samples {

namespace {

bool isIntegerType(const ValueType& type) {
    return type.base == BaseType::Int || type.base == BaseType::UInt || type.base == BaseType::Bool;
}

// Every technique the compiler called runnable must also have linked.
bool linked(gl::Effect& effect, Diagnostics& out) {
    bool ok = true;
    const CompiledEffect& compiled = effect.compiled();
    for (uint32_t t = 0; t < effect.techniqueCount() && t < compiled.techniques.size(); ++t) {
        if (compiled.techniques[t].runnable && !effect.technique(t).runnable()) {
            out.error({compiled.desc.path, 0, 0},
                      "technique '" + compiled.techniques[t].name + "' did not link; still drawing the last good effect");
            ok = false;
        }
    }
    return ok;
}

// Sorted, unique, no empty names: equal sets compare equal.
std::vector<std::string> normalized(std::vector<std::string> names) {
    names.erase(std::remove(names.begin(), names.end(), std::string()), names.end());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

}  // namespace

struct LiveEffect::Warmup {
    mutable std::mutex mutex;
    std::string unavailable;              // why there is no warm-up ("" = fine so far)
    std::set<std::string> renderKeys;     // programs the render context's current effect has
    // Reloader thread only (after construction):
    std::unique_ptr<GraphicsContext> context;
    std::unique_ptr<gl::Device> device;
    bool tried = false;

    void fail(std::string why) {
        std::lock_guard lock(mutex);
        unavailable = std::move(why);
    }
    bool ok() const {
        std::lock_guard lock(mutex);
        return unavailable.empty();
    }
    // Worker: makes the context current and its Device, once.
    bool ready() {
        if (device) return true;
        if (tried || !ok()) return false;
        tried = true;
        if (!context || !context->makeCurrent()) {
            fail("the shared context cannot be made current on the reloader's thread");
            return false;
        }
        GraphicsContext* c = context.get();
        gl::DeviceResult created = gl::Device::create([c](const char* name) { return c->getProcAddress(name); });
        if (!created.device) {
            std::string why = "the shared context has no usable GL 4.5 device";
            for (const auto& d : created.diagnostics.items()) why += ": " + d.message;
            fail(why);
            context->releaseCurrent();
            return false;
        }
        device = std::move(created.device);
        device->enableParallelShaderCompile();
        return true;
    }
    // Worker, when its thread ends: GL objects go with the context still current there.
    void workerExit() {
        device.reset();
        if (context) context->releaseCurrent();
    }
};

bool LiveEffect::warmupActive() const { return m_warmup && m_warmup->ok(); }

std::string LiveEffect::warmupUnavailable() const {
    if (!m_warmup) return {};
    std::lock_guard lock(m_warmup->mutex);
    return m_warmup->unavailable;
}

LiveEffect::LiveEffect(gl::Device& device, std::string path, LiveEffectOptions options)
    : m_device(device),
      m_path(std::move(path)),
      m_selection(std::make_shared<TechniqueSelection>()),
      m_shaderCache(options.reuseShaders ? std::make_shared<ShaderMemoryCache>() : nullptr),
      m_preprocessMemo(options.incrementalPreprocess ? std::make_shared<PreprocessMemo>() : nullptr) {
    m_buildOptions.gpu.shareLinkedPrograms = options.sharePrograms;
    m_buildOptions.load.defines = options.defines;
    m_buildOptions.compile.cacheDir = options.compileCacheDir;
    m_selection->techniques = normalized(std::move(options.techniques));
    if (options.warmupContext && options.sharePrograms) {
        m_warmup = std::make_shared<Warmup>();
        ContextResult shared = options.warmupContext();
        if (shared.context) {
            m_warmup->context = std::move(shared.context);
        } else {
            std::string why = "no context sharing the render context's objects";
            for (const auto& d : shared.diagnostics.items()) why += ": " + d.message;
            m_warmup->fail(why);
        }
    }
    gl::WarmupOptions warmupOptions;
    warmupOptions.effect = effectOptionsFor(m_buildOptions);
    warmupOptions.viewport = options.warmupViewport;
    warmupOptions.draw = options.warmupDraw;
    BuildFunction build = [base = m_buildOptions, selection = m_selection, cache = m_shaderCache,
                           memo = m_preprocessMemo, cancel = m_cancel, warmup = m_warmup,
                           warmupOptions = std::move(warmupOptions)](const std::string& effectPath) {
        BuildOptions build = base;
        build.compile.cancel = cancel.get();  // quitting abandons a long compile between shaders
        build.compile.memoryCache = cache.get();  // null: none
        build.load.preprocessMemo = memo.get();   // null: none
        {
            std::lock_guard lock(selection->mutex);
            build.compile.techniques = selection->techniques;
        }
        BuildOutput out = buildForReload(effectPath, build);
        if (!warmup) return out;
        if (out.effect && warmup->ready()) {
            gl::WarmupOptions o = warmupOptions;
            o.alreadyOnRenderContext = [&warmup](const std::string& key) {
                std::lock_guard lock(warmup->mutex);
                return warmup->renderKeys.count(key) != 0;
            };
            gl::WarmupResult warmed = gl::warmUpPrograms(*warmup->device, *out.effect, o);
            out.diagnostics.append(warmed.diagnostics);
            out.warmupMilliseconds = warmed.linkMilliseconds + warmed.drawMilliseconds;
            out.programsWarmed = warmed.programsLinked;
            if (warmed.programs && !warmed.diagnostics.hasErrors()) out.prepared = std::move(warmed.programs);
            else out.effect = nullptr;  // a worker-side link failure is a failed build
        }
        if (!warmup->ok())
            out.diagnostics.warning({effectPath, 0, 0}, "reload warm-up is off (" + [&] {
                std::lock_guard lock(warmup->mutex);
                return warmup->unavailable;
            }() + "); new programs compile on the render thread");
        return out;
    };
    ReloadOptions reload;
    reload.timing = options.timing;
    if (m_warmup) reload.onWorkerExit = [warmup = m_warmup] { warmup->workerExit(); };
    if (options.onBuild) reload.onAttempt = [wake = options.onBuild](const ReloadAttempt&) { wake(); };
    m_reloader = std::make_unique<Reloader>(m_path, std::move(build), std::move(reload));
    m_reloader->start();
}

void LiveEffect::require(std::vector<std::string> techniques) {
    techniques = normalized(std::move(techniques));
    {
        std::lock_guard lock(m_selection->mutex);
        if (techniques == m_selection->techniques) return;
        m_selection->techniques = techniques;
    }
    // Fewer techniques needs no rebuild now (the next edit compiles only these); a missing one does.
    bool missing = !m_effect;
    if (m_effect && techniques.empty())
        for (uint32_t t = 0; t < m_effect->techniqueCount(); ++t) missing = missing || !m_effect->technique(t).compiled();
    if (m_effect)
        for (const std::string& name : techniques) {
            gl::Technique* t = m_effect->findTechnique(name);
            missing = missing || !t || !t->compiled();
        }
    if (missing) m_reloader->requestReload();
}

std::vector<std::string> LiveEffect::requiredTechniques() const {
    std::lock_guard lock(m_selection->mutex);
    return m_selection->techniques;
}

LiveEffect::~LiveEffect() {
    *m_cancel = true;  // a reload in flight stops at its next shader, so quitting is immediate
    m_reloader->stop();  // the worker tore its GL down (onWorkerExit)
    m_reloader.reset();  // unadopted warm-up programs are deleted here, on the render context
    m_effect.reset();
    m_warmup.reset();    // the shared context, on the thread that made it
}

bool LiveEffect::failing() const { return !m_lastAttemptSwapped && m_diagnostics.hasErrors(); }

bool LiveEffect::waitForAttempts(uint64_t count, std::chrono::milliseconds timeout) {
    bool reached = m_reloader->waitForAttempts(count, timeout);
    update();
    return reached;
}

bool LiveEffect::update() {
    if (m_reloader->attempts() == m_attemptsSeen) return false;
    ReloadSnapshot snap = m_reloader->snapshot();
    m_attemptsSeen = snap.attempts;
    m_diagnostics = snap.last.diagnostics;
    m_lastAttemptSwapped = false;
    if (snap.generation == m_generationSeen || !snap.effect) return false;
    m_generationSeen = snap.generation;

    auto start = std::chrono::steady_clock::now();
    // Programs linked (and drawn with) on the reloader's shared context become this Device's
    // shared programs; held until create() below has picked them up.
    std::vector<std::shared_ptr<gl::Object>> warmed;
    if (auto* prepared = static_cast<gl::PreparedPrograms*>(snap.prepared.get()))
        warmed = gl::adoptPreparedPrograms(m_device, *prepared);
    gl::EffectResult created = createStage(m_device, *snap.effect, m_buildOptions);
    double createMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    m_diagnostics.append(created.diagnostics);
    if (!created.effect) {
        m_diagnostics.error({m_path, 0, 0}, "the GL runtime could not build the effect; still drawing the last good one");
        return false;
    }
    if (!linked(*created.effect, m_diagnostics)) return false;

    for (const auto& [name, numbers] : m_overrides) applyOverride(*created.effect, name, numbers, &m_diagnostics);
    m_effect = std::move(created.effect);  // frees the previous effect's GL objects
    ++m_swaps;
    m_lastAttemptSwapped = true;
    m_lastSwap = {};
    m_lastSwap.attempt = snap.last;
    m_lastSwap.glCreateMilliseconds = createMs;
    m_lastSwap.programsLinked = created.programsLinked;
    m_lastSwap.programsReused = created.programsReused;
    m_lastSwap.warmupMilliseconds = snap.last.warmupMilliseconds;
    m_lastSwap.programsWarmed = snap.last.programsWarmed;
    if (m_warmup) {
        std::vector<std::string> keys = m_effect->programKeys();
        std::lock_guard lock(m_warmup->mutex);
        m_warmup->renderKeys = std::set<std::string>(keys.begin(), keys.end());
    }
    return true;
}

void LiveEffect::frameDrawn() {
    if (m_lastSwap.frameDrawn || m_swaps == 0) return;
    m_lastSwap.frameDrawn = true;
    m_lastSwap.saveToFrameMilliseconds =
        std::chrono::duration<double, std::milli>(ReloadClock::now() - m_lastSwap.attempt.firstEvent).count();
}

bool LiveEffect::applyOverride(gl::Effect& effect, const std::string& name, const std::vector<float>& numbers,
                               Diagnostics* out) {
    gl::ParameterHandle handle = effect.parameter(name);
    if (!handle) {
        if (out) out->warning({m_path, 0, 0}, "the effect has no parameter '" + name + "' any more; its value is kept for later");
        return false;
    }
    bool ok;
    if (isIntegerType(handle.type)) {
        std::vector<int32_t> ints(numbers.begin(), numbers.end());
        ok = effect.set(handle, std::span<const int32_t>(ints));
    } else {
        ok = effect.set(handle, std::span<const float>(numbers));
    }
    if (!ok && out) {
        out->warning({m_path, 0, 0}, "the value set for '" + name + "' no longer fits its type; using the file's default");
        resetToDefault(effect, name);
    }
    return ok;
}

void LiveEffect::resetToDefault(gl::Effect& effect, const std::string& name) {
    gl::ParameterHandle handle = effect.parameter(name);
    if (!handle) return;
    const ParameterDesc& desc = effect.parameterDesc(handle);
    std::vector<float> numbers(handle.type.componentCount(), 0.0f);
    if (desc.defaultValue)
        for (size_t i = 0; i < numbers.size() && i < desc.defaultValue->numbers.size(); ++i)
            numbers[i] = float(desc.defaultValue->numbers[i]);
    if (isIntegerType(handle.type)) {
        std::vector<int32_t> ints(numbers.begin(), numbers.end());
        effect.set(handle, std::span<const int32_t>(ints));
    } else {
        effect.set(handle, std::span<const float>(numbers));
    }
}

void LiveEffect::setOverride(const std::string& name, std::vector<float> numbers) {
    if (m_effect) applyOverride(*m_effect, name, numbers, nullptr);
    m_overrides[name] = std::move(numbers);
}

void LiveEffect::clearOverride(const std::string& name) {
    m_overrides.erase(name);
    if (m_effect) resetToDefault(*m_effect, name);
}

}  // namespace fxrt::samples
