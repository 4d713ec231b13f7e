// The paper's 16-bit power-moment transforms, its bias table, and each storage's accumulation
// and normalization (moment_storage.h); half and unorm16 codes by shading/formats.h's rules.
#include "moment_storage.h"

#include "shading/formats.h"

namespace oitref::moments {

namespace {

// The 16-bit transforms of the paper's code for n = 2, 3, 4, as row-major n x n matrices
// acting on the odd moments (b_1, b_3, ...) and on the even ones (b_2, b_4, ...): q = Q b +
// offset, b = D (q - offset), D = Q^-1 to the digits given.
struct Quantization {
    const double *odd, *even, *oddInverse, *evenInverse, *evenOffset;
};

constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kOdd2[] = {1.5, -2.0, kSqrt3 / 2.0, -2.0 * kSqrt3 / 9.0};
constexpr double kEven2[] = {4.0, -4.0, 0.5, 0.5};
constexpr double kOddInverse2[] = {-1.0 / 3.0, kSqrt3, -0.75, 0.75 * kSqrt3};
constexpr double kEvenInverse2[] = {0.125, 1.0, -0.125, 1.0};
constexpr double kEvenOffset2[] = {0.0, 0.0};

constexpr double kOdd3[] = {2.5,           -10.0,          8.0,           -1.87499864450,
                            4.20757543111, -1.83257678661, 1.26583039016, -1.47644882902,
                            0.71061660238};
constexpr double kEven3[] = {4.0,  -4.0,           0.0,           9.0,           -24.0,
                             16.0, -0.57759806484, 4.61936647543, -3.07953906655};
constexpr double kOddInverse3[] = {-0.02877789192, 0.47635550422, 1.55242808973,
                                   0.09995235706,  0.84532580931, 1.05472570761,
                                   0.25893353755,  0.90779616657, 0.83327335647};
constexpr double kEvenInverse3[] = {0.00001253044,  0.16668494186, 0.86602540579,
                                    -0.24998746956, 0.16668494186, 0.86602540579,
                                    -0.37498825271, 0.21876713299, 0.81189881793};
constexpr double kEvenOffset3[] = {0.0, 0.0, 0.018888946};

constexpr double kOdd4[] = {
    3.48044635732474,  -27.5760737514826,  55.1267384344761,   -31.5311110403183,
    1.26797185782836,  -0.928755808743913, -2.07520453231032,  1.23598848322588,
    -2.1671560004294,  6.17950199592966,   -0.276515571579297, -4.23583042392097,
    0.974332879165755, -0.443426830933027, -0.360491648368785, 0.310149466050223};
constexpr double kEven4[] = {
    0.280504133158527, -0.757633844606942, 0.392179589334688,  -0.887531871812237,
    -2.01362265883247, 0.221551373038988,  -1.06107954265125,  2.83887201588367,
    -7.31010494985321, 13.9855979699139,   -0.114305766176437, -7.4361899359832,
    -15.8954215629556, 79.6186327084103,   -127.457278992502,  63.7349456687829};
constexpr double kOddInverse4[] = {
    -0.00482399708502382, -0.423201508674231, 0.0348312382605129, 1.67179208266592,
    -0.0233402218644408,  -0.832829097046478, 0.0193406040499625, 1.21021509068975,
    -0.010888537031885,   -0.926393772997063, -0.11723394414779,  0.983723301818275,
    -0.0308713357806732,  -0.937989172670245, -0.218033377677099, 0.845991731322996};
constexpr double kEvenInverse4[] = {
    -0.976220278891035, -0.456139260269401, -0.0504335521016742, 0.000838800390651085,
    -1.04828341778299,  -0.229726640510149, 0.0259608334616091,  -0.00133632693205861,
    -1.03115268628604,  -0.077844420809897, 0.00443408851014257, -0.0103744938457406,
    -0.996038443434636, 0.0175438624416783, -0.0361414253243963, -0.00317839994022725};
constexpr double kEvenOffset4[] = {0.972481993925964, 1.0, 0.999179192513328, 0.991778293073131};

constexpr Quantization kQuantization[] = {
    {kOdd2, kEven2, kOddInverse2, kEvenInverse2, kEvenOffset2},
    {kOdd3, kEven3, kOddInverse3, kEvenInverse3, kEvenOffset3},
    {kOdd4, kEven4, kOddInverse4, kEvenInverse4, kEvenOffset4},
};
constexpr double kOddOffset = 0.5;

// out[2 i + parity] = sum_j m[i][j] in[2 j + parity], in float as a shader would.
void transform(int n, const double* m, int parity, const float* in, float* out) {
    for (int i = 0; i < n; ++i) {
        float s = 0.0f;
        for (int j = 0; j < n; ++j) s += float(m[i * n + j]) * in[2 * j + parity];
        out[2 * i + parity] = s;
    }
}

// q = Q b, without the offset.
void quantizeLinear(int n, const float* b, float* q) {
    const Quantization& t = kQuantization[n - 2];
    transform(n, t.odd, 0, b, q);
    transform(n, t.even, 1, b, q);
}

float offset(int n, int k) {
    return float(k % 2 == 0 ? kOddOffset : kQuantization[n - 2].evenOffset[k / 2]);
}

// The paper's biases, [basis][n - 2][32-bit, 16-bit], and its bias vectors for power moments.
constexpr float kBias[2][3][2] = {{{5e-7f, 6e-5f}, {5e-6f, 6e-4f}, {5e-5f, 2.5e-3f}},
                                  {{4e-7f, 4e-4f}, {8e-7f, 6.5e-4f}, {1.5e-6f, 8.5e-4f}}};
constexpr float kBiasVector32[3][kMaxReals] = {
    {0.0f, 0.375f, 0.0f, 0.375f},
    {0.0f, 0.48f, 0.0f, 0.451f, 0.0f, 0.45f},
    {0.0f, 0.75f, 0.0f, 0.67666666666666664f, 0.0f, 0.63f, 0.0f, 0.60030303030303034f}};
constexpr float kBiasVector16[3][kMaxReals] = {{0.0f, 0.628f, 0.0f, 0.628f},
                                               {0.0f, 0.5566f, 0.0f, 0.489f, 0.0f, 0.47869382f},
                                               {0.0f, 0.42474916387959866f, 0.0f,
                                                0.22407802675585284f, 0.0f, 0.15369230769230768f,
                                                0.0f, 0.12900440529089119f}};

}  // namespace

void quantizePower(int n, const float* b, float* q) {
    quantizeLinear(n, b, q);
    for (int k = 0; k < 2 * n; ++k) q[k] += offset(n, k);
}

void dequantizePower(int n, const float* q, float* b) {
    float shifted[kMaxReals];
    for (int k = 0; k < 2 * n; ++k) shifted[k] = q[k] - offset(n, k);
    const Quantization& t = kQuantization[n - 2];
    transform(n, t.oddInverse, 0, shifted, b);
    transform(n, t.evenInverse, 1, shifted, b);
}

float momentBias(Basis basis, int n, Storage storage) {
    return kBias[basis == Basis::Power ? 0 : 1][n - 2][storage == Storage::Float32 ? 0 : 1];
}

const float* powerBiasVector(int n, Storage storage) {
    return storage == Storage::Unorm16 ? kBiasVector16[n - 2] : kBiasVector32[n - 2];
}

template <Storage S>
void accumulate(Basis basis, int n, float& b0, Stored<S>* m, float a, const float* values) {
    const int reals = 2 * n;
    if constexpr (S == Storage::Float32) {
        for (int k = 0; k < reals; ++k) m[k] += a * values[k];
        b0 += a;
    } else if constexpr (S == Storage::Half) {
        for (int k = 0; k < reals; ++k) m[k] = floatToHalf(halfToFloat(m[k]) + a * values[k]);
        b0 += a;
    } else {
        // Read, un-normalize with the old b_0, add, normalize with the new one, write.
        float sum[kMaxReals], added[kMaxReals];
        const bool power = basis == Basis::Power;
        if (power) quantizeLinear(n, values, added);
        for (int k = 0; k < reals; ++k) {
            const float stored = unormToFloat(m[k], 16);
            sum[k] = (power ? stored - offset(n, k) : stored * 2.0f - 1.0f) * b0 +
                     a * (power ? added[k] : values[k]);
        }
        b0 += a;
        for (int k = 0; k < reals; ++k) {
            const float normalized = sum[k] / b0;
            m[k] = std::uint16_t(
                floatToUnorm(power ? normalized + offset(n, k) : normalized * 0.5f + 0.5f, 16));
        }
    }
}

template <Storage S> void normalize(Basis basis, int n, float b0, const Stored<S>* m, float* out) {
    const int reals = 2 * n;
    if constexpr (S == Storage::Float32) {
        for (int k = 0; k < reals; ++k) out[k] = m[k] / b0;
    } else if constexpr (S == Storage::Half) {
        for (int k = 0; k < reals; ++k) out[k] = halfToFloat(m[k]) / b0;
    } else if (basis == Basis::Power) {
        float q[kMaxReals];
        for (int k = 0; k < reals; ++k) q[k] = unormToFloat(m[k], 16);
        dequantizePower(n, q, out);
    } else {
        for (int k = 0; k < reals; ++k) out[k] = unormToFloat(m[k], 16) * 2.0f - 1.0f;
    }
}

template void accumulate<Storage::Float32>(Basis, int, float&, float*, float, const float*);
template void accumulate<Storage::Half>(Basis, int, float&, std::uint16_t*, float, const float*);
template void accumulate<Storage::Unorm16>(Basis, int, float&, std::uint16_t*, float, const float*);
template void normalize<Storage::Float32>(Basis, int, float, const float*, float*);
template void normalize<Storage::Half>(Basis, int, float, const std::uint16_t*, float*);
template void normalize<Storage::Unorm16>(Basis, int, float, const std::uint16_t*, float*);

}  // namespace oitref::moments
