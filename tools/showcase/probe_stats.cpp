#include "probe_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fxrt::showcase {
namespace {

double rowZ(uint32_t y, uint32_t height) { return 1.0 - 2.0 * (y + 0.5) / height; }

ErrorStats statsOf(std::vector<double>& errors, uint64_t holes, uint64_t partial) {
    ErrorStats s;
    s.samples = errors.size() + holes;
    s.holes = holes;
    s.partial = partial;
    if (errors.empty()) return s;
    double sum = 0.0;
    for (double e : errors) sum += e;
    s.mean = sum / errors.size();
    size_t k = std::min(errors.size() - 1, size_t(std::ceil(0.99 * errors.size())) - 1);
    std::nth_element(errors.begin(), errors.begin() + k, errors.end());
    s.p99 = errors[k];
    s.max = *std::max_element(errors.begin(), errors.end());
    return s;
}

}  // namespace

double decodeError(const uint8_t* p) { return (p[0] * 256.0 + p[1]) / 10000.0; }
double decodeLuminance(const uint8_t* p) { return (p[0] * 256.0 + p[1]) / 65535.0; }

ErrorReport errorReport(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, const ProbeBands& bands) {
    std::vector<double> all, centre, rim;
    uint64_t holesAll = 0, holesCentre = 0, holesRim = 0, partialAll = 0, partialCentre = 0, partialRim = 0;
    for (uint32_t y = 0; y < height; ++y) {
        double z = std::abs(rowZ(y, height));
        bool inCentre = z >= bands.centreMinAbsZ, inRim = z <= bands.rimMaxAbsZ;
        for (uint32_t x = 0; x < width; ++x) {
            const uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
            bool hole = p[2] > 191, partial = !hole && p[2] > 63;
            if (partial) {
                ++partialAll;
                partialCentre += inCentre;
                partialRim += inRim;
            }
            if (hole) {
                ++holesAll;
                holesCentre += inCentre;
                holesRim += inRim;
                continue;
            }
            double e = decodeError(p);
            all.push_back(e);
            if (inCentre) centre.push_back(e);
            if (inRim) rim.push_back(e);
        }
    }
    return {statsOf(all, holesAll, partialAll), statsOf(centre, holesCentre, partialCentre), statsOf(rim, holesRim, partialRim)};
}

SeamReport seamReport(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, double seamBand,
                      double referenceLo, double referenceHi) {
    SeamReport r;
    std::vector<double> rowMean(height, 0.0);
    double sum = 0.0, minimum = 1e9;
    uint64_t n = 0;
    auto lum = [&](uint32_t x, uint32_t y) { return decodeLuminance(&rgba[(size_t(y) * width + x) * 4]); };
    for (uint32_t y = 0; y < height; ++y) {
        bool near = std::abs(rowZ(y, height)) < seamBand;
        for (uint32_t x = 0; x < width; ++x) {
            double l = lum(x, y);
            if (near) {
                sum += l;
                minimum = std::min(minimum, l);
                ++n;
            }
        }
    }
    r.meanNearSeam = n ? sum / n : 0.0;
    r.minNearSeam = n ? minimum : 0.0;
    // Row pair straddling z = 0, and reference pairs.
    double across = 0.0, elsewhere = 0.0;
    uint64_t nAcross = 0, nElsewhere = 0;
    for (uint32_t y = 0; y + 1 < height; ++y) {
        double z0 = rowZ(y, height), z1 = rowZ(y + 1, height);
        bool straddles = z0 > 0.0 && z1 <= 0.0;
        double az = std::min(std::abs(z0), std::abs(z1));
        bool reference = !straddles && az > referenceLo && std::max(std::abs(z0), std::abs(z1)) < referenceHi;
        if (!straddles && !reference) continue;
        for (uint32_t x = 0; x < width; ++x) {
            double d = std::abs(lum(x, y) - lum(x, y + 1));
            if (straddles) { across += d; ++nAcross; }
            else { elsewhere += d; ++nElsewhere; }
        }
    }
    r.stepAcrossSeam = nAcross ? across / nAcross : 0.0;
    r.stepElsewhere = nElsewhere ? elsewhere / nElsewhere : 0.0;
    return r;
}

std::string formatStats(const ErrorStats& s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "mean %7.3f  p99 %7.3f  max %7.3f mrad  holes %llu (+%llu partly empty) of %llu", s.mean * 1e3,
                  s.p99 * 1e3, s.max * 1e3, (unsigned long long)s.holes, (unsigned long long)s.partial,
                  (unsigned long long)s.samples);
    return buf;
}

}  // namespace fxrt::showcase
