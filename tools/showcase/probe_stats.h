// fxrt showcase: decoding the probe images of effects/include/environment_probe.fxh and
// turning them into the quality figures (angular error per band, holes, seam metrics).
//
// Owned by the showcase. Pure functions over RGBA8 pixels read back from a probe pass;
// no GL. Probe pixel (x, y) of a W x H probe stands for the direction with azimuth
// 2 pi (x + 0.5) / W and z = 1 - 2 (y + 0.5) / H in the map's basis.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fxrt::showcase {

struct ErrorStats {
    uint64_t samples = 0;
    uint64_t holes = 0;    // lookups that returned nothing (alpha < 0.5)
    uint64_t partial = 0;  // lookups that blended in an unwritten texel (0.5 <= alpha < 0.999)
    double mean = 0.0, p99 = 0.0, max = 0.0;  // radians, over the non-hole samples (partial ones included)
    // Every lookup that touched an unwritten texel inside the map: what "no holes" asks.
    uint64_t emptyTouched() const { return holes + partial; }
};

struct ProbeBands {
    double centreMinAbsZ = 0.9;  // |z| >= this: around the two map centres
    double rimMaxAbsZ = 0.05;    // |z| <= this: around the rim (the paraboloids' seam)
};

struct ErrorReport {
    ErrorStats all, centre, rim;
};

// rgba: width * height * 4 bytes of a ProbeError pass.
ErrorReport errorReport(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, const ProbeBands& bands = {});
double decodeError(const uint8_t* pixel);        // radians
double decodeLuminance(const uint8_t* pixel);    // 0..1

struct SeamReport {
    double meanNearSeam = 0.0, minNearSeam = 0.0;  // luminance over rows with |z| < band
    // Mean |L(row) - L(next row)| for the row pair straddling z = 0, and for the same
    // step between rows elsewhere (reference rows with band2 < |z| < band3).
    double stepAcrossSeam = 0.0, stepElsewhere = 0.0;
};

SeamReport seamReport(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, double seamBand = 0.002,
                      double referenceLo = 0.02, double referenceHi = 0.1);

// "mean 1.23 p99 4.56 max 7.89 mrad  holes 0 (+0 partly empty) of 1234"
std::string formatStats(const ErrorStats& stats);

}  // namespace fxrt::showcase
