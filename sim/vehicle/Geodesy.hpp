// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

namespace sim {

// Flat-earth conversion around the home point: adequate for the few hundred metres a scenario
// spans (error well under a centimetre per 100 m).
struct GeoOrigin {
    double lat_deg = 47.397742;  // PX4 SITL's default home
    double lon_deg = 8.545594;
    double alt_amsl_m = 488.0;

    static constexpr double kEarthRadius_m = 6378137.0;
    static constexpr double kDegToRad = M_PI / 180.0;

    void toGeo(double north_m, double east_m, double& lat_deg_out, double& lon_deg_out) const {
        lat_deg_out = lat_deg + north_m / kEarthRadius_m / kDegToRad;
        lon_deg_out = lon_deg + east_m / (kEarthRadius_m * std::cos(lat_deg * kDegToRad)) / kDegToRad;
    }
    void toNed(double lat, double lon, double& north_m, double& east_m) const {
        north_m = (lat - lat_deg) * kDegToRad * kEarthRadius_m;
        east_m = (lon - lon_deg) * kDegToRad * kEarthRadius_m * std::cos(lat_deg * kDegToRad);
    }
};

}  // namespace sim
