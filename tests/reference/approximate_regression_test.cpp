// Measured errors of the approximate strategies against the ground truth, kept as regression
// bounds (the "per-scene regression thresholds"): mean absolute RGBA error, RMSE and
// the share of pixels with a channel off by more than 1/255, at 256x256, as `oitref validate`
// prints them (bench/error_tables.py prints the same figures as docs/error-tables.md). Measured
// on 2026-12-15. A change of more than 5 % either way (a zero stays zero) means the strategy,
// the reference or the scene changed; update a row only when that change is intended.
#include "app/compare_command.h"
#include "oit/renderer.h"
#include "oit/wboit_weights.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace oitref {
namespace {

struct Measured {
    const char* scene;
    const char* strategy;
    const char* option;  // "", "weight=NAME" (--wboit-weight) or "layers=K" (--peel-layers)
    double meanAbs, rmse;
    double percentOver8Bit;
};

const Measured kMeasured[] = {
    {"planes:order=f2b", "blend-unsorted", "", 2.445e-01, 3.020e-01, 100},
    {"planes:order=f2b", "additive", "", 5.762e-01, 6.660e-01, 100},
    {"planes:order=f2b", "multiplicative", "", 4.238e-01, 5.396e-01, 100},
    {"planes:order=f2b", "sorted-object", "", 0.000e+00, 0.000e+00, 0},
    {"planes:order=f2b", "sorted-object-zwrite", "", 0.000e+00, 0.000e+00, 0},
    {"planes:order=f2b", "sorted-triangle", "", 0.000e+00, 0.000e+00, 0},
    {"planes:order=f2b", "wboit", "", 1.621e-01, 1.883e-01, 100},
    {"planes:order=f2b", "wboit-prepass", "", 1.521e-01, 1.762e-01, 100},
    {"cyclic-triangles", "blend-unsorted", "", 6.456e-04, 1.270e-02, 1.033},
    {"cyclic-triangles", "additive", "", 9.239e-02, 2.168e-01, 40.17},
    {"cyclic-triangles", "multiplicative", "", 9.368e-02, 2.198e-01, 40.17},
    {"cyclic-triangles", "sorted-object", "", 6.456e-04, 1.270e-02, 1.033},
    {"cyclic-triangles", "sorted-object-zwrite", "", 6.456e-04, 1.270e-02, 1.033},
    {"cyclic-triangles", "sorted-triangle", "", 6.456e-04, 1.270e-02, 1.033},
    {"cyclic-triangles", "wboit", "", 2.026e-03, 1.411e-02, 4.132},
    {"cyclic-triangles", "wboit-prepass", "", 2.583e-03, 1.797e-02, 4.132},
    {"intersecting", "blend-unsorted", "", 9.789e-03, 4.290e-02, 7.803},
    {"intersecting", "additive", "", 6.830e-02, 1.706e-01, 27.77},
    {"intersecting", "multiplicative", "", 7.558e-02, 1.868e-01, 27.77},
    {"intersecting", "sorted-object", "", 7.959e-04, 1.123e-02, 0.9583},
    {"intersecting", "sorted-object-zwrite", "", 1.277e-03, 1.638e-02, 0.9613},
    {"intersecting", "sorted-triangle", "", 4.086e-04, 8.328e-03, 0.3937},
    {"intersecting", "wboit", "", 4.209e-03, 1.771e-02, 8.754},
    {"intersecting", "wboit-prepass", "", 5.302e-03, 2.220e-02, 8.76},
    {"three-objects", "blend-unsorted", "", 1.371e-02, 5.804e-02, 10.7},
    {"three-objects", "additive", "", 6.296e-02, 1.733e-01, 22.16},
    {"three-objects", "multiplicative", "", 6.190e-02, 1.693e-01, 22.16},
    {"three-objects", "sorted-object", "", 4.675e-04, 7.296e-03, 1.411},
    {"three-objects", "sorted-object-zwrite", "", 1.061e-03, 1.227e-02, 1.526},
    {"three-objects", "sorted-triangle", "", 3.400e-05, 1.691e-03, 0.148},
    {"three-objects", "wboit", "", 3.570e-03, 1.613e-02, 10.93},
    {"three-objects", "wboit-prepass", "", 6.166e-03, 2.633e-02, 11.15},
    {"three-objects:two_sided=true", "blend-unsorted", "", 2.548e-02, 9.213e-02, 16.53},
    {"three-objects:two_sided=true", "additive", "", 7.578e-02, 2.119e-01, 22.16},
    {"three-objects:two_sided=true", "multiplicative", "", 6.226e-02, 1.730e-01, 22.16},
    {"three-objects:two_sided=true", "sorted-object", "", 1.248e-02, 4.746e-02, 16.32},
    {"three-objects:two_sided=true", "sorted-object-zwrite", "", 1.333e-02, 4.733e-02, 16.54},
    {"three-objects:two_sided=true", "sorted-triangle", "", 1.762e-04, 3.962e-03, 0.6104},
    {"three-objects:two_sided=true", "wboit", "", 9.238e-03, 3.291e-02, 19.03},
    {"three-objects:two_sided=true", "wboit-prepass", "", 1.203e-02, 4.217e-02, 19.1},
    {"half-moon", "blend-unsorted", "", 5.400e-11, 1.627e-09, 0},
    {"half-moon", "additive", "", 3.144e-02, 1.078e-01, 13.27},
    {"half-moon", "multiplicative", "", 3.104e-02, 1.060e-01, 13.27},
    {"half-moon", "sorted-object", "", 6.887e-04, 9.286e-03, 0.9766},
    {"half-moon", "sorted-object-zwrite", "", 1.209e-03, 1.491e-02, 0.9781},
    {"half-moon", "sorted-triangle", "", 5.400e-11, 1.627e-09, 0},
    {"half-moon", "wboit", "", 2.472e-04, 3.326e-03, 0.9766},
    {"half-moon", "wboit-prepass", "", 3.443e-04, 4.643e-03, 0.9766},
    {"three-meshes-pan", "blend-unsorted", "", 1.028e-02, 3.833e-02, 16.72},
    {"three-meshes-pan", "additive", "", 7.979e-02, 1.717e-01, 47.63},
    {"three-meshes-pan", "multiplicative", "", 6.204e-02, 1.321e-01, 47.63},
    {"three-meshes-pan", "sorted-object", "", 1.532e-03, 1.469e-02, 2.711},
    {"three-meshes-pan", "sorted-object-zwrite", "", 1.671e-03, 1.544e-02, 2.777},
    {"three-meshes-pan", "sorted-triangle", "", 1.276e-04, 4.263e-03, 0.2014},
    {"three-meshes-pan", "wboit", "", 4.527e-03, 1.622e-02, 19.41},
    {"three-meshes-pan", "wboit-prepass", "", 5.929e-03, 2.062e-02, 19.56},
    {"three-meshes-pan", "wboit", "weight=a", 4.527e-03, 1.622e-02, 19.41},
    {"three-meshes-pan", "wboit", "weight=b", 5.929e-03, 2.062e-02, 19.56},
    {"three-meshes-pan", "wboit", "weight=c", 5.929e-03, 2.062e-02, 19.56},
    {"three-meshes-pan", "wboit", "weight=d", 5.929e-03, 2.062e-02, 19.56},
    {"three-meshes-pan", "wboit", "weight=eq7", 4.527e-03, 1.622e-02, 19.41},
    {"three-meshes-pan", "wboit", "weight=eq8", 4.007e-03, 1.472e-02, 19.04},
    {"three-meshes-pan", "wboit", "weight=eq9", 5.928e-03, 2.061e-02, 19.56},
    {"three-meshes-pan", "wboit", "weight=eq10", 3.791e-03, 1.419e-02, 18.88},
    {"wide", "blend-unsorted", "", 9.536e-05, 1.805e-03, 0.5936},
    {"wide", "additive", "", 3.523e-02, 1.193e-01, 12.23},
    {"wide", "multiplicative", "", 3.384e-02, 1.134e-01, 12.23},
    {"wide", "sorted-object", "", 3.639e-05, 1.220e-03, 0.177},
    {"wide", "sorted-object-zwrite", "", 3.318e-04, 8.738e-03, 0.1968},
    {"wide", "sorted-triangle", "", 3.658e-11, 1.072e-09, 0},
    {"wide", "wboit", "", 4.920e-05, 8.816e-04, 0.6287},
    {"wide", "wboit-prepass", "", 5.480e-05, 9.837e-04, 0.6363},
    {"deep", "blend-unsorted", "", 2.945e-02, 1.117e-01, 18.97},
    {"deep", "additive", "", 8.396e-02, 2.349e-01, 23.29},
    {"deep", "multiplicative", "", 6.774e-02, 1.923e-01, 23.29},
    {"deep", "sorted-object", "", 2.758e-04, 5.835e-03, 0.9155},
    {"deep", "sorted-object-zwrite", "", 5.078e-04, 8.242e-03, 0.9979},
    {"deep", "sorted-triangle", "", 2.467e-06, 3.657e-04, 0.01373},
    {"deep", "wboit", "", 1.137e-02, 4.274e-02, 18.92},
    {"deep", "wboit-prepass", "", 1.305e-02, 4.785e-02, 18.96},
    {"deep-occluded", "blend-unsorted", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "additive", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "multiplicative", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "sorted-object", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "sorted-object-zwrite", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "sorted-triangle", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "wboit", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "wboit-prepass", "", 0.000e+00, 0.000e+00, 0},
    {"particles", "blend-unsorted", "", 6.540e-04, 2.473e-03, 8.076},
    {"particles", "additive", "", 7.999e-02, 2.351e-01, 15.69},
    {"particles", "multiplicative", "", 3.159e-02, 9.983e-02, 15.69},
    {"particles", "sorted-object", "", 2.120e-09, 8.797e-09, 0},
    {"particles", "sorted-object-zwrite", "", 2.120e-09, 8.797e-09, 0},
    {"particles", "sorted-triangle", "", 2.120e-09, 8.797e-09, 0},
    {"particles", "wboit", "", 7.117e-04, 3.353e-03, 6.592},
    {"particles", "wboit-prepass", "", 1.434e-03, 7.269e-03, 6.592},
    {"particles:smoke_z=-1", "blend-unsorted", "", 7.866e-03, 9.157e-03, 100},
    {"particles:smoke_z=-1", "additive", "", 4.868e-01, 5.624e-01, 100},
    {"particles:smoke_z=-1", "multiplicative", "", 2.593e-01, 2.998e-01, 100},
    {"particles:smoke_z=-1", "sorted-object", "", 2.924e-08, 3.613e-08, 0},
    {"particles:smoke_z=-1", "sorted-object-zwrite", "", 2.924e-08, 3.613e-08, 0},
    {"particles:smoke_z=-1", "sorted-triangle", "", 2.924e-08, 3.613e-08, 0},
    {"particles:smoke_z=-1", "wboit", "", 5.149e-03, 2.298e-02, 4.858},
    {"particles:smoke_z=-1", "wboit-prepass", "", 7.544e-03, 2.241e-02, 100},
    {"engine", "blend-unsorted", "", 1.048e-02, 4.004e-02, 18.7},
    {"engine", "additive", "", 9.068e-02, 2.319e-01, 21.76},
    {"engine", "multiplicative", "", 6.968e-02, 1.802e-01, 21.76},
    {"engine", "sorted-object", "", 1.048e-02, 4.004e-02, 18.7},
    {"engine", "sorted-object-zwrite", "", 2.782e-02, 8.615e-02, 20.23},
    {"engine", "sorted-triangle", "", 7.038e-04, 5.961e-03, 3.897},
    {"engine", "wboit", "", 6.816e-03, 2.437e-02, 20.12},
    {"engine", "wboit-prepass", "", 7.504e-03, 2.708e-02, 20.22},
    {"atrium", "blend-unsorted", "", 1.465e-04, 1.463e-03, 2.118},
    {"atrium", "additive", "", 9.680e-02, 1.863e-01, 42.77},
    {"atrium", "multiplicative", "", 1.193e-01, 2.289e-01, 42.77},
    {"atrium", "sorted-object", "", 1.117e-05, 2.839e-04, 0.2228},
    {"atrium", "sorted-object-zwrite", "", 4.757e-04, 1.201e-02, 0.2228},
    {"atrium", "sorted-triangle", "", 4.073e-05, 6.905e-04, 0.6577},
    {"atrium", "wboit", "", 4.807e-05, 4.511e-04, 1.378},
    {"atrium", "wboit-prepass", "", 7.176e-05, 7.629e-04, 1.62},
    {"many-lights", "blend-unsorted", "", 6.185e-03, 8.606e-02, 4.398},
    {"many-lights", "additive", "", 1.142e-01, 4.857e-01, 63.84},
    {"many-lights", "multiplicative", "", 8.122e-02, 4.591e-01, 63.84},
    {"many-lights", "sorted-object", "", 1.823e-03, 3.052e-02, 3.416},
    {"many-lights", "sorted-object-zwrite", "", 2.064e-03, 3.031e-02, 3.838},
    {"many-lights", "sorted-triangle", "", 2.696e-05, 1.001e-03, 0.1999},
    {"many-lights", "wboit", "", 5.490e-03, 1.110e-01, 21.43},
    {"many-lights", "wboit-prepass", "", 2.489e-02, 3.205e-01, 26.27},
    {"hairball", "blend-unsorted", "", 2.372e-02, 5.336e-02, 43.94},
    {"hairball", "additive", "", 2.281e-01, 3.923e-01, 46.6},
    {"hairball", "multiplicative", "", 1.162e-01, 2.081e-01, 46.6},
    {"hairball", "sorted-object", "", 2.372e-02, 5.336e-02, 43.94},
    {"hairball", "sorted-object-zwrite", "", 2.510e-02, 5.759e-02, 44.09},
    {"hairball", "sorted-triangle", "", 5.283e-03, 1.470e-02, 31.38},
    {"hairball", "wboit", "", 1.682e-02, 3.678e-02, 44.32},
    {"hairball", "wboit-prepass", "", 1.757e-02, 3.840e-02, 44.43},
    {"particles:smoke_z=-1", "wboit", "weight=a", 5.149e-03, 2.298e-02, 4.858},
    {"particles:smoke_z=-1", "wboit", "weight=b", 6.355e-03, 1.582e-02, 100},
    {"particles:smoke_z=-1", "wboit", "weight=c", 5.048e-03, 8.542e-03, 100},
    {"particles:smoke_z=-1", "wboit", "weight=d", 5.048e-03, 8.542e-03, 100},
    {"particles:smoke_z=-1", "wboit", "weight=eq7", 3.895e-03, 1.585e-02, 4.858},
    {"particles:smoke_z=-1", "wboit", "weight=eq8", 7.078e-03, 1.981e-02, 100},
    {"particles:smoke_z=-1", "wboit", "weight=eq9", 9.159e-03, 3.111e-02, 100},
    {"particles:smoke_z=-1", "wboit", "weight=eq10", 4.467e-03, 2.404e-02, 4.858},
    {"planes:order=f2b", "presort-lf*", "", 8.630e-03, 9.547e-03, 100},
    {"planes:order=f2b", "presort-lf-merge2*", "", 8.630e-03, 9.547e-03, 100},
    {"planes:order=f2b", "presort-cs*", "", 8.630e-03, 9.547e-03, 100},
    {"cyclic-triangles", "presort-lf*", "", 0.000e+00, 0.000e+00, 0},
    {"cyclic-triangles", "presort-lf-merge2*", "", 0.000e+00, 0.000e+00, 0},
    {"cyclic-triangles", "presort-cs*", "", 0.000e+00, 0.000e+00, 0},
    {"intersecting", "presort-lf*", "", 1.489e-11, 9.295e-10, 0},
    {"intersecting", "presort-lf-merge2*", "", 1.489e-11, 9.295e-10, 0},
    {"intersecting", "presort-cs*", "", 1.489e-11, 9.295e-10, 0},
    {"three-objects", "presort-lf*", "", 2.050e-10, 3.589e-09, 0},
    {"three-objects", "presort-lf-merge2*", "", 2.050e-10, 3.589e-09, 0},
    {"three-objects", "presort-cs*", "", 2.050e-10, 3.589e-09, 0},
    {"three-objects:two_sided=true", "presort-lf*", "", 3.436e-05, 5.507e-04, 0.6592},
    {"three-objects:two_sided=true", "presort-lf-merge2*", "", 3.436e-05, 5.507e-04, 0.6592},
    {"three-objects:two_sided=true", "presort-cs*", "", 3.436e-05, 5.507e-04, 0.6592},
    {"half-moon", "presort-lf*", "", 3.115e-11, 1.302e-09, 0},
    {"half-moon", "presort-lf-merge2*", "", 3.115e-11, 1.302e-09, 0},
    {"half-moon", "presort-cs*", "", 3.115e-11, 1.302e-09, 0},
    {"three-meshes-pan", "presort-lf*", "", 2.863e-11, 8.370e-10, 0},
    {"three-meshes-pan", "presort-lf-merge2*", "", 2.863e-11, 8.370e-10, 0},
    {"three-meshes-pan", "presort-cs*", "", 2.863e-11, 8.370e-10, 0},
    {"wide", "presort-lf*", "", 1.643e-11, 7.550e-10, 0},
    {"wide", "presort-lf-merge2*", "", 1.643e-11, 7.550e-10, 0},
    {"wide", "presort-cs*", "", 1.643e-11, 7.550e-10, 0},
    {"deep", "presort-lf*", "", 3.886e-04, 1.885e-03, 6.432},
    {"deep", "presort-lf-merge2*", "", 3.886e-04, 1.885e-03, 6.432},
    {"deep", "presort-cs*", "", 3.886e-04, 1.885e-03, 6.432},
    {"deep-occluded", "presort-lf*", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "presort-lf-merge2*", "", 0.000e+00, 0.000e+00, 0},
    {"deep-occluded", "presort-cs*", "", 0.000e+00, 0.000e+00, 0},
    {"particles", "presort-lf*", "", 9.874e-10, 5.318e-09, 0},
    {"particles", "presort-lf-merge2*", "", 9.874e-10, 5.318e-09, 0},
    {"particles", "presort-cs*", "", 9.874e-10, 5.318e-09, 0},
    {"particles:smoke_z=-1", "presort-lf*", "", 7.388e-09, 1.484e-08, 0},
    {"particles:smoke_z=-1", "presort-lf-merge2*", "", 7.388e-09, 1.484e-08, 0},
    {"particles:smoke_z=-1", "presort-cs*", "", 7.388e-09, 1.484e-08, 0},
    {"engine", "presort-lf*", "", 3.208e-04, 1.535e-03, 6.14},
    {"engine", "presort-lf-merge2*", "", 3.208e-04, 1.535e-03, 6.14},
    {"engine", "presort-cs*", "", 3.208e-04, 1.535e-03, 6.14},
    {"atrium", "presort-lf*", "", 4.430e-09, 1.457e-08, 0},
    {"atrium", "presort-lf-merge2*", "", 4.430e-09, 1.457e-08, 0},
    {"atrium", "presort-cs*", "", 4.430e-09, 1.457e-08, 0},
    {"many-lights", "presort-lf*", "", 2.742e-09, 1.893e-08, 0},
    {"many-lights", "presort-lf-merge2*", "", 2.742e-09, 1.893e-08, 0},
    {"many-lights", "presort-cs*", "", 2.742e-09, 1.893e-08, 0},
    {"hairball", "presort-lf*", "", 1.989e-03, 3.864e-03, 39.01},
    {"hairball", "presort-lf-merge2*", "", 1.989e-03, 3.864e-03, 39.01},
    {"hairball", "presort-cs*", "", 1.989e-03, 3.864e-03, 39.01},
    {"three-objects", "peel", "layers=1", 1.279e-02, 5.474e-02, 11.33},
    {"three-objects", "dual-peel", "layers=1", 1.279e-02, 5.474e-02, 11.33},
    {"three-objects", "peel", "layers=2", 2.070e-03, 1.517e-02, 3.258},
    {"three-objects", "dual-peel", "layers=2", 2.238e-03, 1.658e-02, 3.258},
    {"three-objects", "peel", "layers=3", 1.840e-04, 3.121e-03, 0.5615},
    {"three-objects", "dual-peel", "layers=3", 1.772e-04, 3.187e-03, 0.5615},
    {"three-objects", "peel", "layers=4", 5.151e-06, 3.614e-04, 0.03815},
    {"three-objects", "dual-peel", "layers=4", 1.263e-05, 8.662e-04, 0.03815},
    {"three-objects", "peel", "layers=5", 1.312e-07, 4.000e-05, 0.001526},
    {"three-objects", "dual-peel", "layers=5", 1.942e-07, 5.740e-05, 0.001526},
    {"three-objects", "peel", "layers=6", 2.050e-10, 3.589e-09, 0},
    {"three-objects", "dual-peel", "layers=6", 2.897e-10, 4.302e-09, 0},
    {"particles-approach", "blend-unsorted", "", 5.802e-04, 2.304e-03, 7.153},
    {"particles-approach", "additive", "", 7.603e-02, 2.297e-01, 14.84},
    {"particles-approach", "multiplicative", "", 2.935e-02, 9.525e-02, 14.84},
    {"particles-approach", "sorted-object", "", 2.123e-09, 8.778e-09, 0},
    {"particles-approach", "sorted-object-zwrite", "", 2.123e-09, 8.778e-09, 0},
    {"particles-approach", "sorted-triangle", "", 2.123e-09, 8.778e-09, 0},
    {"particles-approach", "wboit", "", 5.912e-04, 2.936e-03, 6.627},
    {"particles-approach", "wboit-prepass", "", 1.208e-03, 6.319e-03, 7.014},
    {"particles-approach", "presort-lf*", "", 9.156e-10, 5.121e-09, 0},
    {"particles-approach", "presort-lf-merge2*", "", 9.156e-10, 5.121e-09, 0},
    {"particles-approach", "presort-cs*", "", 9.156e-10, 5.121e-09, 0},
};

StrategyOptions optionsOf(const std::string& option) {
    StrategyOptions o;
    if (option.rfind("weight=", 0) == 0) o.wboit.weight = *wboit::parseWeight(option.substr(7));
    if (option.rfind("layers=", 0) == 0) o.peel.layers = std::stoi(option.substr(7));
    return o;
}

// One scene per test: its reference is rendered once for all of its rows.
class ApproximateError : public testing::TestWithParam<std::string> {};

TEST_P(ApproximateError, StaysAtItsMeasuredValues) {
    Scene scene = loadScene(GetParam());
    scene.setResolution(256, 256);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const ReferenceResult ref = renderReference(in, scene.background, {2, false, std::nullopt});
    int rows = 0;
    for (const Measured& m : kMeasured) {
        if (m.scene != GetParam()) continue;
        ++rows;
        const RenderResult r = render(in, scene.background, m.strategy,
                                      {2, ExecutionMode::TileParallel, optionsOf(m.option)});
        const ImageComparison c = compareImages(r.image, ref.image, 1e-5);
        const std::string what = GetParam() + " " + m.strategy + " " + m.option;
        // validate prints 4 significant digits: 5 % is far above that rounding. Figures at
        // float-rounding level (exact by construction here) get an absolute floor of 1e-7, and
        // the share one pixel, so that they do not follow the last bit of the compiler.
        const double pixel = 100.0 / (256.0 * 256.0);
        EXPECT_NEAR(c.meanAbs, m.meanAbs, std::max(0.05 * m.meanAbs, 1e-7)) << what;
        EXPECT_NEAR(c.rmse, m.rmse, std::max(0.05 * m.rmse, 1e-7)) << what;
        EXPECT_NEAR(100.0 * c.shareOver8Bit, m.percentOver8Bit,
                    std::max(0.05 * m.percentOver8Bit, pixel))
            << what;
        std::cout << "[ measured ] " << what << ": mean abs " << c.meanAbs << ", RMSE " << c.rmse
                  << ", PSNR " << c.psnr << " dB, max abs " << c.maxAbs << ", "
                  << 100.0 * c.shareOver8Bit << " % over 1/255\n";
    }
    EXPECT_GT(rows, 0);
}

std::vector<std::string> scenes() {
    std::vector<std::string> s;
    for (const Measured& m : kMeasured)
        if (std::find(s.begin(), s.end(), m.scene) == s.end()) s.push_back(m.scene);
    return s;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ApproximateError, testing::ValuesIn(scenes()),
                         [](const testing::TestParamInfo<std::string>& p) {
                             std::string name = p.param;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

}  // namespace
}  // namespace oitref
