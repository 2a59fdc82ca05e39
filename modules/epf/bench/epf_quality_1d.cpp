// Denoising quality on 1-D signals: thesis 2.3.4 / Table 2.2, our filter next to Gaussian, bilateral and
// median filters. Prints Markdown tables (quoted in the module README).
//
// Signals (thesis 2.3.4, 1000 samples, x = 0..999). The thesis gives the shapes but not the amplitudes;
// all three are scaled to the range [0, A], A = --amplitude (default 100) (the thesis' "No denoising" s&p RMSEs, 15.2 / 14.1 /
// 12.9, are what salt-and-pepper to the signal's min/max gives for a range of about 100):
//   1) alternating line: f = 0 on [0,100), 100 on [100,200), ... (switches every 100 samples)
//   2) sawtooth:         f = x - 100 floor(x / 100)               (0 .. 99)
//   3) sinusoid:         f = 50 + 50 sin(2 pi x / 250)            (wave length 250)
// Noise: Gaussian with mean 1 and sigma 10 (thesis Fig. 2.13-2.15 captions: "mean of 1 and standard
// deviation sigma = 10"), salt-and-pepper on 5 % of the samples (each sample independently with p = 0.05,
// set to the signal's min or max with equal odds), or both (Gaussian first, then s&p, as in 2.3.3).
// Error: RMSE (Eq. 2.14) per trial against the clean signal, averaged over trials; PSNR (Eq. 2.15) with
// peak max(clean signal) of the mean RMSE (a per-trial PSNR mean is unbounded when a trial is restored
// exactly). Data and filtering in CV_32F.
//
// Tuning (fair to every filter): for each cell (signal x noise) every filter picks the setting of its grid
// with the lowest mean RMSE over --tune-trials separate tuning trials (other seeds), and is then measured
// on --trials test trials. Grids (full run):
//   epf default / epf thesis: d in {3,5,7,9,11,15,21,31,41,61,81} x tau in {2,3,5,10,15,20,30,40,60,90,130,200}
//              (epf default also impulseFactor k in {0.5,1,2,3} and trustExponent p in {1,4}; the row
//              "EPF default, 4-arg API" tunes d and tau only, edgePreservingFilter(src, dst, d, tau), and
//              "EPF auto, 4-arg API" d only, with tau = EPF_THRESHOLD_AUTO)
//   Gaussian:  k in {3,5,7,9,11,15,21,31,41,61} x sigma in {0.5,1,2,3,5,8,12,20}
//   bilateral: d in {5,9,15,25,41,61,81} x sigma_colour in {10,20,30,50,100,200,400} x sigma_space in {2,5,10,20,40,60}
//              (cv::bilateralFilter on a 1 x n Mat: its disc of radius d/2 reflects the single row, so the
//              spatial weight of offset dx sums over the disc's rows - still a symmetric 1-D kernel)
//   median:    k in {3,5,7,9,11,15,21,31,41} (plain 1-D running median, reflect-101 border)
// Smaller grids chose settings on their ends, so the ranges were widened; a chosen setting that still lies
// on an end of its grid is marked "(grid end)" in the table - there the optimum may lie outside.
// A second table runs the fixed settings of thesis 2.3.4 (EPF N=11 tau=30, Gaussian 7 / sigma 3,
// bilateral sigma 30 / 30, median 9) on the same test trials.
//
// Options:
//   --trials N         test trials per cell (default 1000, thesis: 1000)
//   --tune-trials N    tuning trials per cell (default 100)
//   --seed N           base seed (default 20234)
//   --sigma S --gauss-mean M --sp P   noise (default 10, 1, 0.05)
//   --amplitude A      signal range [0, A] (default 100)
//   --no-fixed         skip the table of the thesis' fixed settings
//   --plain-only       skip the "EPF default" row with the full parameter grid (the slowest one)
//   --quick            20 trials, 5 tuning trials, tiny grids (smoke test)
#include "bench_util.hpp"

#include <opencv2/core/utility.hpp>
#include <opencv2/epf.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

using namespace epf_bench;

namespace {

constexpr int kSamples = 1000;

/** A 1 x n CV_32F signal in, a 1 x n CV_32F signal out. */
using Filter1D = std::function<void(const cv::Mat&, cv::Mat&)>;

/** One parameter setting of a filter: a label for the table and the call. */
struct Setting {
    std::string label;
    Filter1D run;
    bool onGridEdge = false;  // a parameter sits at the end of its grid range (the optimum may lie beyond)
};

/** True if v is the first or last value of a grid axis with more than one value. */
template <typename T>
bool atEnd(const std::vector<T>& axis, T v) {
    return axis.size() > 1 && (v == axis.front() || v == axis.back());
}

/** A filter of the comparison with its tuning grid. */
struct Method {
    std::string name;
    std::vector<Setting> grid;
    bool ours = false;  // an EPF default-mode row (not a peer)
};

struct Signal {
    std::string name;
    cv::Mat clean;  // 1 x kSamples CV_32F
    double minValue, maxValue;
};

struct NoiseModel {
    std::string name;
    bool gaussian;
    bool saltAndPepper;
};

struct NoiseLevels {
    double sigma, mean, spFraction;
};

Signal makeSignal(const std::string& name, const std::function<double(int)>& f) {
    Signal s{name, cv::Mat(1, kSamples, CV_32F), 0, 0};
    for (int x = 0; x < kSamples; ++x) s.clean.at<float>(x) = float(f(x));
    cv::minMaxLoc(s.clean, &s.minValue, &s.maxValue);
    return s;
}

std::vector<Signal> thesisSignals(double a) {
    return {
        makeSignal("1) alternating line", [a](int x) { return (x / 100) % 2 ? a : 0.0; }),
        makeSignal("2) sawtooth", [a](int x) { return a / 100.0 * (x - 100.0 * std::floor(x / 100.0)); }),
        makeSignal("3) sinusoid", [a](int x) { return a / 2 * (1.0 + std::sin(2.0 * CV_PI * x / 250.0)); }),
    };
}

const std::vector<NoiseModel> kNoises = {{"Gauss", true, false}, {"s&p", false, true}, {"Gauss+s&p", true, true}};

/** Thesis Table 2.2 RMSE: [signal][filter][noise], filters in the order none, EPF, bilateral, Gaussian, median. */
const double kThesisRmse[3][5][3] = {
    {{10.0, 15.2, 18.1}, {2.6, 3.9, 5.1}, {6.9, 15.2, 16.5}, {6.0, 7.8, 8.7}, {5.1, 4.1, 6.0}},
    {{10.0, 14.1, 17.1}, {3.7, 4.6, 6.6}, {7.0, 14.0, 15.5}, {7.6, 8.8, 9.6}, {5.7, 5.8, 7.4}},
    {{10.0, 12.9, 16.1}, {2.7, 2.6, 4.4}, {6.7, 12.8, 14.4}, {3.9, 5.0, 6.3}, {4.1, 0.6, 4.5}},
};
enum ThesisRow { kNone = 0, kEpf = 1, kBilateral = 2, kGaussian = 3, kMedian = 4 };

cv::Mat corrupt(const Signal& s, const NoiseModel& noise, const NoiseLevels& levels, uint64_t seed) {
    cv::RNG rng(seed);
    cv::Mat noisy = s.clean.clone();
    float* v = noisy.ptr<float>();
    for (int x = 0; x < kSamples; ++x) {
        if (noise.gaussian) v[x] += float(levels.mean + rng.gaussian(levels.sigma));
        if (noise.saltAndPepper && rng.uniform(0.0, 1.0) < levels.spFraction)
            v[x] = float(rng.uniform(0, 2) ? s.maxValue : s.minValue);
    }
    return noisy;
}

/** Plain running median of odd width k with reflect-101 borders (cv::medianBlur takes float only for
    k = 3 and 5). */
void median1D(const cv::Mat& in, cv::Mat& out, int k) {
    const int n = in.cols, r = k / 2;
    const float* src = in.ptr<float>();
    out.create(1, n, CV_32F);
    float* dst = out.ptr<float>();
    std::vector<float> window(k);
    for (int i = 0; i < n; ++i) {
        for (int j = -r; j <= r; ++j) window[j + r] = src[cv::borderInterpolate(i + j, n, cv::BORDER_REFLECT_101)];
        std::nth_element(window.begin(), window.begin() + r, window.end());
        dst[i] = window[r];
    }
}

Setting epfSetting(int mode, int d, double tau, double impulseFactor = 3.0, int trustExponent = 1) {
    cv::epf::EdgePreservingParams p;
    p.mode = mode;
    p.windowSize = {d};
    p.threshold = tau;
    p.impulseFactor = impulseFactor;
    p.trustExponent = trustExponent;
    const std::string k = mode == cv::epf::EPF_MODE_DEFAULT ? " k=" + fmt(impulseFactor, impulseFactor < 1 ? 1 : 0) +
                                                                  " p=" + std::to_string(trustExponent)
                                                            : "";
    return {"d=" + std::to_string(d) + " t=" + fmt(tau, 0) + k,
            [p](const cv::Mat& in, cv::Mat& out) { cv::epf::edgePreservingFilter(in, out, p); }};
}

/** edgePreservingFilter(src, dst, d, tau): the plain API a new user calls (tau may be EPF_THRESHOLD_AUTO). */
Setting plainSetting(int d, double tau) {
    const std::string t = tau == cv::epf::EPF_THRESHOLD_AUTO ? "auto" : fmt(tau, 0);
    return {"d=" + std::to_string(d) + " t=" + t,
            [d, tau](const cv::Mat& in, cv::Mat& out) { cv::epf::edgePreservingFilter(in, out, d, tau); }};
}

Setting gaussianSetting(int k, double sigma) {
    return {"k=" + std::to_string(k) + " s=" + fmt(sigma, sigma < 1 ? 1 : 0),
            [k, sigma](const cv::Mat& in, cv::Mat& out) {
                cv::GaussianBlur(in, out, cv::Size(k, 1), sigma, 0, cv::BORDER_REFLECT_101);
            }};
}

Setting bilateralSetting(int d, double sigmaColour, double sigmaSpace) {
    return {"d=" + std::to_string(d) + " sc=" + fmt(sigmaColour, 0) + " ss=" + fmt(sigmaSpace, 0),
            [d, sigmaColour, sigmaSpace](const cv::Mat& in, cv::Mat& out) {
                cv::bilateralFilter(in, out, d, sigmaColour, sigmaSpace);
            }};
}

Setting medianSetting(int k) {
    return {"k=" + std::to_string(k), [k](const cv::Mat& in, cv::Mat& out) { median1D(in, out, k); }};
}

template <typename A, typename B, typename Make>
std::vector<Setting> grid2(const std::vector<A>& as, const std::vector<B>& bs, Make make) {
    std::vector<Setting> grid;
    for (const A& a : as)
        for (const B& b : bs) {
            grid.push_back(make(a, b));
            grid.back().onGridEdge = atEnd(as, a) || atEnd(bs, b);
        }
    return grid;
}

std::vector<Method> tunedMethods(bool quick, bool plainOnly) {
    using IV = std::vector<int>;
    using DV = std::vector<double>;
    const IV epfD = quick ? IV{9, 11} : IV{3, 5, 7, 9, 11, 15, 21, 31, 41, 61, 81};
    const DV epfT = quick ? DV{20, 30} : DV{2, 3, 5, 10, 15, 20, 30, 40, 60, 90, 130, 200};
    const IV gaussK = quick ? IV{7} : IV{3, 5, 7, 9, 11, 15, 21, 31, 41, 61};
    const DV gaussS = quick ? DV{3} : DV{0.5, 1, 2, 3, 5, 8, 12, 20};
    const IV bilD = quick ? IV{9} : IV{5, 9, 15, 25, 41, 61, 81};
    const DV bilC = quick ? DV{30} : DV{10, 20, 30, 50, 100, 200, 400};
    const DV bilS = quick ? DV{5} : DV{2, 5, 10, 20, 40, 60};
    const IV medK = quick ? IV{9} : IV{3, 5, 7, 9, 11, 15, 21, 31, 41};

    std::vector<Setting> bilateral;
    for (int d : bilD)
        for (double c : bilC)
            for (double s : bilS) {
                bilateral.push_back(bilateralSetting(d, c, s));
                bilateral.back().onGridEdge = atEnd(bilD, d) || atEnd(bilC, c) || atEnd(bilS, s);
            }
    // Our default mode also tunes impulseFactor and trustExponent (its third and fourth parameters).
    const DV epfK = quick ? DV{3} : DV{0.5, 1, 2, 3};
    const IV epfP = quick ? IV{1} : IV{1, 4};
    std::vector<Setting> epfDefaultGrid;
    for (int pe : epfP)
        for (double k : epfK)
            for (Setting st : grid2(epfD, epfT, [k, pe](int d, double t) {
                     return epfSetting(cv::epf::EPF_MODE_DEFAULT, d, t, k, pe);
                 })) {
                // p = 1 is the lower bound of the parameter, not a grid end
                st.onGridEdge = st.onGridEdge || atEnd(epfK, k) || (epfP.size() > 1 && pe == epfP.back());
                epfDefaultGrid.push_back(st);
            }
    std::vector<Setting> median;
    for (int k : medK) {
        median.push_back(medianSetting(k));
        median.back().onGridEdge = atEnd(medK, k);
    }
    // The plain 4-argument API, edgePreservingFilter(src, dst, d, tau), and its automatic threshold: d and tau
    // only, every other parameter at its default
    const std::vector<Setting> plainGrid = grid2(epfD, epfT, [](int d, double t) { return plainSetting(d, t); });
    std::vector<Setting> autoGrid;
    for (int d : epfD) {
        autoGrid.push_back(plainSetting(d, cv::epf::EPF_THRESHOLD_AUTO));
        autoGrid.back().onGridEdge = atEnd(epfD, d);
    }
    std::vector<Method> methods = {
        {"No denoising", {{"", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }}}},
        {"**EPF default**", epfDefaultGrid, true},
        {"**EPF default, 4-arg API**", plainGrid, true},
        {"**EPF auto, 4-arg API**", autoGrid, true},
        {"EPF thesis mode",
         grid2(epfD, epfT, [](int d, double t) { return epfSetting(cv::epf::EPF_MODE_THESIS, d, t); })},
        {"Bilateral", bilateral},
        {"Gaussian", grid2(gaussK, gaussS, gaussianSetting)},
        {"Median", median},
    };
    if (plainOnly) methods.erase(methods.begin() + 1);
    return methods;
}

/** The settings thesis 2.3.4 used for Table 2.2, one per filter. */
std::vector<Method> thesisFixedMethods() {
    // OpenCV derives the diameter from sigma_space when d <= 0 (radius round(1.5 sigma)); the thesis gives
    // no diameter, so that is the most literal reading of "sigma_c = 30, sigma_s = 30".
    return {
        {"No denoising", {{"", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }}}},
        {"**EPF default**", {epfSetting(cv::epf::EPF_MODE_DEFAULT, 11, 30)}, true},
        {"EPF thesis mode", {epfSetting(cv::epf::EPF_MODE_THESIS, 11, 30)}},
        {"Bilateral", {bilateralSetting(0, 30, 30)}},
        {"Gaussian", {gaussianSetting(7, 3)}},
        {"Median", {medianSetting(9)}},
    };
}

/** Thesis Table 2.2 row for a method row (every EPF row is shown next to the thesis EPF). */
int thesisRowOf(const Method& m) {
    if (m.name == "No denoising") return kNone;
    if (m.name == "Bilateral") return kBilateral;
    if (m.name == "Gaussian") return kGaussian;
    if (m.name == "Median") return kMedian;
    return kEpf;
}

struct Score {
    double rmse = 0, psnr = 0;
};

/** Mean RMSE / PSNR of one setting over the given noisy trials (trials run in parallel, summed in order
    so the result does not depend on the thread count). */
Score evaluate(const Setting& setting, const Signal& signal, const std::vector<cv::Mat>& noisy) {
    std::vector<double> rmse(noisy.size());
    cv::parallel_for_(cv::Range(0, int(noisy.size())), [&](const cv::Range& r) {
        cv::Mat out;
        for (int t = r.start; t < r.end; ++t) {
            setting.run(noisy[t], out);
            rmse[t] = cv::norm(out, signal.clean, cv::NORM_L2) / std::sqrt(double(kSamples));
        }
    });
    Score s;
    for (double e : rmse) s.rmse += e;
    s.rmse /= double(noisy.size());
    // PSNR of the mean RMSE: a per-trial mean would be unbounded when a filter restores a trial exactly
    // (e.g. the median on s&p-only data).
    s.psnr = 20.0 * std::log10(signal.maxValue / std::max(s.rmse, 1e-12));
    return s;
}

/** The grid setting with the lowest mean RMSE on the tuning trials. */
const Setting& tune(const Method& m, const Signal& signal, const std::vector<cv::Mat>& tuning) {
    size_t best = 0;
    double bestRmse = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < m.grid.size() && m.grid.size() > 1; ++i) {
        const double e = evaluate(m.grid[i], signal, tuning).rmse;
        if (e < bestRmse) bestRmse = e, best = i;
    }
    return m.grid[best];
}

std::vector<cv::Mat> trials(const Signal& s, const NoiseModel& noise, const NoiseLevels& levels, uint64_t seed,
                            int count) {
    std::vector<cv::Mat> out;
    for (int t = 0; t < count; ++t) out.push_back(corrupt(s, noise, levels, seed + uint64_t(t)));
    return out;
}

struct CellResult {
    std::vector<Score> scores;          // per method
    std::vector<std::string> settings;  // chosen setting per method
    std::vector<bool> onGridEdge;       // chosen setting at an end of its grid
};

struct RunConfig {
    int testTrials, tuneTrials;
    uint64_t seed;
    NoiseLevels levels;
};

/** Seeds: test and tuning trials of every cell come from disjoint ranges. */
uint64_t cellSeed(const RunConfig& c, size_t signal, size_t noise, bool tuning) {
    return c.seed + 10000000ull * signal + 1000000ull * noise + (tuning ? 500000ull : 0ull);
}

CellResult runCell(const std::vector<Method>& methods, const Signal& s, size_t si, size_t ni, const RunConfig& c) {
    const std::vector<cv::Mat> test = trials(s, kNoises[ni], c.levels, cellSeed(c, si, ni, false), c.testTrials);
    const std::vector<cv::Mat> tuning = trials(s, kNoises[ni], c.levels, cellSeed(c, si, ni, true), c.tuneTrials);
    CellResult r;
    for (const Method& m : methods) {
        const Setting& chosen = tune(m, s, tuning);
        r.scores.push_back(evaluate(chosen, s, test));
        r.settings.push_back(chosen.label);
        r.onGridEdge.push_back(chosen.onGridEdge);
    }
    return r;
}

/** Index of the lowest RMSE among the denoising methods (index 0, no denoising, excluded). */
size_t bestMethod(const CellResult& cell) {
    size_t best = 1;
    for (size_t m = 2; m < cell.scores.size(); ++m)
        if (cell.scores[m].rmse < cell.scores[best].rmse) best = m;
    return best;
}

/** True if our row `ours` has strictly the lowest RMSE of itself and every method that is not ours
    (the thesis mode included). */
bool strictlyBest(const std::vector<Method>& methods, const CellResult& cell, size_t ours) {
    for (size_t m = 1; m < cell.scores.size(); ++m)
        if (!methods[m].ours && cell.scores[m].rmse <= cell.scores[ours].rmse) return false;
    return true;
}

/** RMSE table with the thesis value in parentheses, best per cell in bold; returns, per method, the cells
    it wins against every method that is not ours (0 for the peers). */
std::vector<int> printRmseTable(const std::vector<Method>& methods, const std::vector<Signal>& signals,
                                const std::vector<std::vector<CellResult>>& cells, bool withSettings) {
    std::vector<std::string> header = {"signal", "filter"};
    for (const NoiseModel& n : kNoises) header.push_back(n.name + " RMSE (thesis)");
    for (const NoiseModel& n : kNoises) header.push_back(n.name + " PSNR");
    Table table(header);
    std::vector<int> won(methods.size(), 0);
    for (size_t si = 0; si < signals.size(); ++si) {
        for (size_t m = 0; m < methods.size(); ++m) {
            std::vector<std::string> row = {m == 0 ? signals[si].name : "", methods[m].name};
            for (size_t ni = 0; ni < kNoises.size(); ++ni) {
                const CellResult& cell = cells[si][ni];
                std::string v = fmt(cell.scores[m].rmse, 2);
                if (m > 0 && bestMethod(cell) == m) v = "**" + v + "**";
                const int tr = thesisRowOf(methods[m]);
                v += tr >= 0 ? " (" + fmt(kThesisRmse[si][tr][ni], 1) + ")" : "";
                if (withSettings && !cell.settings[m].empty())
                    v += " " + cell.settings[m] + (cell.onGridEdge[m] ? " (grid end)" : "");
                row.push_back(v);
            }
            for (size_t ni = 0; ni < kNoises.size(); ++ni) row.push_back(fmt(cells[si][ni].scores[m].psnr, 1));
            table.add(row);
        }
        for (size_t ni = 0; ni < kNoises.size(); ++ni)
            for (size_t m = 1; m < methods.size(); ++m)
                won[m] += methods[m].ours && strictlyBest(methods, cells[si][ni], m) ? 1 : 0;
    }
    table.print(std::cout);
    return won;
}

std::vector<std::vector<CellResult>> runAll(const std::vector<Method>& methods, const std::vector<Signal>& signals,
                                            const RunConfig& c) {
    std::vector<std::vector<CellResult>> cells(signals.size());
    for (size_t si = 0; si < signals.size(); ++si)
        for (size_t ni = 0; ni < kNoises.size(); ++ni) cells[si].push_back(runCell(methods, signals[si], si, ni, c));
    return cells;
}

int run(int argc, char** argv) {
    const Options o(argc, argv,
                    {"--trials", "--tune-trials", "--seed", "--sigma", "--gauss-mean", "--sp", "--amplitude"},
                    {"--quick", "--no-fixed", "--plain-only"});
    const bool quick = o.flag("--quick");
    RunConfig c;
    c.testTrials = o.integer("--trials", quick ? 20 : 1000);
    c.tuneTrials = o.integer("--tune-trials", quick ? 5 : 100);
    c.seed = uint64_t(o.integer("--seed", 20234));
    c.levels = {o.real("--sigma", 10.0), o.real("--gauss-mean", 1.0), o.real("--sp", 0.05)};
    if (c.testTrials < 1) throw UsageError{"option --trials: must be >= 1, got " + std::to_string(c.testTrials)};
    if (c.tuneTrials < 1) throw UsageError{"option --tune-trials: must be >= 1, got " + std::to_string(c.tuneTrials)};
    if (c.levels.sigma < 0) throw UsageError{"option --sigma: must be >= 0, got " + fmt(c.levels.sigma, 3)};
    if (c.levels.spFraction < 0 || c.levels.spFraction > 1)
        throw UsageError{"option --sp: must be in [0, 1], got " + fmt(c.levels.spFraction, 3)};

    const double amplitude = o.real("--amplitude", 100.0);
    if (amplitude <= 0) throw UsageError{"option --amplitude: must be > 0, got " + fmt(amplitude, 3)};

    printPreamble(std::cout, o);
    const std::vector<Signal> signals = thesisSignals(amplitude);
    std::cout << "Signals of " << kSamples << " samples in [0, " << fmt(amplitude, 1) << "]; Gaussian noise mean "
              << fmt(c.levels.mean, 1) << " sigma " << fmt(c.levels.sigma, 1) << ", s&p on "
              << fmt(100 * c.levels.spFraction, 1) << " % of samples (to the signal's min/max); " << c.testTrials
              << " test trials and " << c.tuneTrials << " tuning trials per cell, seed " << c.seed << ".\n\n";

    const std::vector<Method> methods = tunedMethods(quick, o.flag("--plain-only"));
    const auto cells = runAll(methods, signals, c);
    std::cout << "### Thesis Table 2.2 reproduced, every filter tuned per cell: mean RMSE (thesis RMSE) and the"
                 " chosen setting, mean PSNR [dB]\n\n";
    const std::vector<int> won = printRmseTable(methods, signals, cells, true);
    std::cout << "\nBold: lowest RMSE of the cell.";
    for (size_t m = 0; m < methods.size(); ++m)
        if (methods[m].ours)
            std::cout << " " << methods[m].name << " strictly best (lower RMSE than every other filter, thesis mode"
                      << " included, the other EPF default rows excluded) in " << won[m] << " of 9 cells.";
    std::cout << "\n";
    std::cout << "Thesis values in parentheses (both EPF rows show the thesis' EPF); the thesis used fixed"
                 " settings (next table), not per-cell tuning.\n\n";

    if (!o.flag("--no-fixed")) {
        const std::vector<Method> fixed = thesisFixedMethods();
        const auto fixedCells = runAll(fixed, signals, c);
        std::cout << "### Fixed settings of thesis 2.3.4 (EPF N=11 tau=30, Gaussian 7 sigma 3, bilateral sigma_c 30"
                     " sigma_s 30, median 9): mean RMSE (thesis RMSE), mean PSNR [dB]\n\n";
        const std::vector<int> fixedWon = printRmseTable(fixed, signals, fixedCells, false);
        std::cout << "\nEPF default strictly best in " << fixedWon[1] << " of 9 cells with these settings.\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) { return runMain("epf_quality_1d", argc, argv, run); }
