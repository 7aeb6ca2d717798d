#include "fxrt/parse/constant_intrinsics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include <fmt/format.h>

namespace fxrt {
namespace {

using Values = std::vector<double>;
using Unary = double (*)(double);

double frac(double x) { return x - std::floor(x); }
double saturate(double x) { return std::clamp(x, 0.0, 1.0); }
double rsqrt(double x) { return 1.0 / std::sqrt(x); }
double sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
double radians(double x) { return x * std::numbers::pi / 180.0; }
double degrees(double x) { return x * 180.0 / std::numbers::pi; }
double roundHalfAway(double x) { return std::round(x); }
double exp2(double x) { return std::exp2(x); }
double log2(double x) { return std::log2(x); }
double rcp(double x) { return 1.0 / x; }

const std::map<std::string_view, Unary>& unaries() {
    static const std::map<std::string_view, Unary> table = {
        {"abs", [](double x) { return std::fabs(x); }},  {"acos", [](double x) { return std::acos(x); }},
        {"asin", [](double x) { return std::asin(x); }}, {"atan", [](double x) { return std::atan(x); }},
        {"ceil", [](double x) { return std::ceil(x); }}, {"cos", [](double x) { return std::cos(x); }},
        {"cosh", [](double x) { return std::cosh(x); }}, {"degrees", degrees},
        {"exp", [](double x) { return std::exp(x); }},   {"exp2", exp2},
        {"floor", [](double x) { return std::floor(x); }}, {"frac", frac},
        {"log", [](double x) { return std::log(x); }},   {"log10", [](double x) { return std::log10(x); }},
        {"log2", log2},                                   {"radians", radians},
        {"rcp", rcp},                                     {"round", roundHalfAway},
        {"rsqrt", rsqrt},                                 {"saturate", saturate},
        {"sign", sign},                                   {"sin", [](double x) { return std::sin(x); }},
        {"sinh", [](double x) { return std::sinh(x); }}, {"sqrt", [](double x) { return std::sqrt(x); }},
        {"tan", [](double x) { return std::tan(x); }},   {"tanh", [](double x) { return std::tanh(x); }},
        {"trunc", [](double x) { return std::trunc(x); }},
    };
    return table;
}

using Nary = std::function<double(const std::vector<double>&)>;
struct Componentwise {
    size_t arity;
    Nary f;
};

const std::map<std::string_view, Componentwise>& componentwise() {
    static const std::map<std::string_view, Componentwise> table = {
        {"atan2", {2, [](const Values& a) { return std::atan2(a[0], a[1]); }}},
        {"fmod", {2, [](const Values& a) { return std::fmod(a[0], a[1]); }}},
        {"max", {2, [](const Values& a) { return std::max(a[0], a[1]); }}},
        {"min", {2, [](const Values& a) { return std::min(a[0], a[1]); }}},
        {"pow", {2, [](const Values& a) { return std::pow(a[0], a[1]); }}},
        {"step", {2, [](const Values& a) { return a[1] >= a[0] ? 1.0 : 0.0; }}},
        {"clamp", {3, [](const Values& a) { return std::clamp(a[0], std::min(a[1], a[2]), std::max(a[1], a[2])); }}},
        {"lerp", {3, [](const Values& a) { return a[0] + (a[1] - a[0]) * a[2]; }}},
        {"smoothstep", {3, [](const Values& a) {
             double t = std::clamp((a[2] - a[0]) / (a[1] - a[0]), 0.0, 1.0);
             return t * t * (3.0 - 2.0 * t);
         }}},
    };
    return table;
}

double dot(const Values& a, const Values& b) {
    double s = 0;
    for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
    return s;
}

}  // namespace

bool isConstantIntrinsic(std::string_view name) {
    static const std::vector<std::string_view> vectorOps = {"dot", "length", "normalize", "cross", "distance"};
    return unaries().count(name) || componentwise().count(name) ||
           std::find(vectorOps.begin(), vectorOps.end(), name) != vectorOps.end();
}

bool evaluateIntrinsic(std::string_view name, const std::vector<Values>& args, Values& out, std::string& why) {
    auto arity = [&](size_t n) {
        if (args.size() == n) return true;
        why = fmt::format("'{}' takes {} argument{}, not {}", name, n, n == 1 ? "" : "s", args.size());
        return false;
    };
    for (const auto& a : args)
        if (a.empty()) {
            why = fmt::format("an argument of '{}' has no value", name);
            return false;
        }
    if (auto u = unaries().find(name); u != unaries().end()) {
        if (!arity(1)) return false;
        out.clear();
        for (double x : args[0]) out.push_back(u->second(x));
        return true;
    }
    if (auto c = componentwise().find(name); c != componentwise().end()) {
        if (!arity(c->second.arity)) return false;
        size_t n = 1;
        for (const auto& a : args) {
            if (a.size() != 1 && n != 1 && a.size() != n) {
                why = fmt::format("the arguments of '{}' have different component counts", name);
                return false;
            }
            n = std::max(n, a.size());
        }
        out.assign(n, 0.0);
        Values at(args.size());
        for (size_t k = 0; k < n; ++k) {
            for (size_t j = 0; j < args.size(); ++j) at[j] = args[j][args[j].size() == 1 ? 0 : k];
            out[k] = c->second.f(at);
        }
        return true;
    }
    auto sameSize = [&]() {
        if (args[0].size() == args[1].size()) return true;
        why = fmt::format("the arguments of '{}' have {} and {} components", name, args[0].size(), args[1].size());
        return false;
    };
    if (name == "dot") {
        if (!arity(2) || !sameSize()) return false;
        out = {dot(args[0], args[1])};
        return true;
    }
    if (name == "length") {
        if (!arity(1)) return false;
        out = {std::sqrt(dot(args[0], args[0]))};
        return true;
    }
    if (name == "distance") {
        if (!arity(2) || !sameSize()) return false;
        Values d(args[0].size());
        for (size_t k = 0; k < d.size(); ++k) d[k] = args[0][k] - args[1][k];
        out = {std::sqrt(dot(d, d))};
        return true;
    }
    if (name == "normalize") {
        if (!arity(1)) return false;
        const double len = std::sqrt(dot(args[0], args[0]));
        out = args[0];
        for (double& v : out) v /= len;
        return true;
    }
    if (name == "cross") {
        if (!arity(2)) return false;
        if (args[0].size() != 3 || args[1].size() != 3) {
            why = "'cross' takes two 3-component vectors";
            return false;
        }
        const Values& a = args[0];
        const Values& b = args[1];
        out = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        return true;
    }
    why = fmt::format("'{}' is not an intrinsic fxrt can evaluate at load time", name);
    return false;
}

}  // namespace fxrt
