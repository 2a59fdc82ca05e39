// Denoising quality on colour photos, thesis 2.3.3 protocol, our filter next to the filters users pick
// instead. Prints Markdown tables (see doc/benchmarks.md).
//
// Table 1: Gaussian noise sigma 5 on every channel + salt-and-pepper on one random channel of 4 % of
// the pixels (fixed seeds), PSNR = 20 log10(255 / RMSE) over all channels against the clean image.
// Table 2: Gaussian noise only, sigma 10 and 30, every filter tuned on a small grid (best mean PSNR).
//
// Options:
//   --data DIR          image folder (default $EPF_BENCH_DATA or /usr/share/doc/opencv-doc/examples/data)
//   --images a,b,...    image base names (.jpg or .png), default: the 12 opencv-doc photos of the issue
//   --seed N            base seed (image i uses seed N + i), default 20231
//   --default-d N --default-t T   our default mode (default 9, 20)
//   --thesis-d N  --thesis-t T    thesis mode (default 11, 10: thesis "size/150 but >= 10", made odd)
//   --smooth-k N --smooth-sigma S pre-smoothing of both modes (default 5, 0.3)
//   --grid-d a,b,.. --grid-t a,b,..  grid of our modes for table 2 and --grid (default 3,5,7,9,11,15 / 10,20,30,40,50,80,120,160)
// Peer grids of table 2: median k in {3,5,7}; bilateral d in {5,9,13} x sigma_colour in {20,40,80,110,160} x
// sigma_space in {2,3,5} (widened from {5,9} x {3,5} when the best settings sat on those ends).
//   --grid              also print the mean PSNR of both modes over the grid on the table-1 protocol
//   --no-table2         skip table 2
//   --out DIR           write before/after PNG crops there
//   --quick             first image only, small grids (smoke test)
//   --models a,b,...    instead of tables 1 and 2: the noise-model tables (issue #18), models among
//                       whole4 elem5 elem20 random10 grey gauss5 gauss10 gauss30 thesis, or "all". Every
//                       filter picks its best setting from its grid on the TUNING images (mean PSNR), and is
//                       reported on the REPORT images with that setting (other seeds):
//   --tune-images a,..  tuning set (default: the 5 bundled photos apple,building,butterfly,fruits,home)
//   --report-images a,.. reporting set (default: the 7 other opencv-doc photos of table 1)
//   --fast-peers        without the slow peers NLM and DCT (for tuning runs)
//   --slow-peers        only NLM and DCT next to the epf rows (the two runs together give the whole table)
//   --epf-only          only the epf rows (tuning runs of our filter; "best on" is then meaningless)
//   --grey-report-images a,.. reporting set of the grey model (default: those 7 + aero3,stuff,smarties)
//   --auto-diag         with --models: per image the true and estimated sigma, the automatic and the best tau
//                       (grid 5..160 at d = --diag-d, default 5) and both PSNRs, tuning and reporting images
// Peer grids of the model tables: median k in {3,5}; bilateral d in {5,9} x sigma_colour in {20,40,80,160} x
// sigma_space in {2,5}; non-local means (fastNlMeansDenoising[Colored], template 7, search 21) h in
// {5,10,20,30}; DCT denoising (xphoto::dctDenoising, 8x8 patches: 16x16 takes 3x longer) sigma in
// {5,10,20,40}; guided filter (ximgproc::guidedFilter, the image as its own guide) radius in {1,2,4} x eps in
// {50,200,800,3200}; median 3 then bilateral d in {5,9} x sigma_colour in {20,40,80} x sigma_space in {2,5};
// epf default d in {3,5,7,9} x tau in {5,10,15,20,30,40,60,80,120,160}; epf auto (EPF_THRESHOLD_AUTO) d in
// {3,5,7,9}. All epf rows use the 4-argument edgePreservingFilter(src, dst, d, tau).
#include "bench_util.hpp"
#include "epf_noise_protocol.hpp"

#include <opencv2/epf.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto/dct_image_denoising.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>
#include <opencv2/ximgproc/edgepreserving_filter.hpp>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>

namespace fs = std::filesystem;
using namespace epf_bench;

namespace {

struct Image {
    std::string name;
    cv::Mat clean;
};

/** One denoiser of the comparison: a name for the table and the call. */
struct Method {
    std::string name;
    std::function<void(const cv::Mat&, cv::Mat&)> run;
};

struct EpfSetting {
    int d;
    double t;
};

const std::vector<std::string> kIssueImages = {"baboon", "fruits", "building", "butterfly", "home",    "orange",
                                               "apple",  "messi5", "board",    "aero1",     "leuvenA", "squirrel_cls"};

std::vector<Image> loadImages(const std::string& dir, const std::vector<std::string>& names) {
    if (!fs::is_directory(dir))
        throw UsageError{"image folder '" + dir + "' does not exist (install opencv-doc or pass --data DIR)"};
    std::vector<Image> images;
    for (const std::string& name : names) {
        cv::Mat img;
        for (const char* ext : {".jpg", ".png"}) {
            const fs::path p = fs::path(dir) / (name + ext);
            if (fs::exists(p)) img = cv::imread(p.string(), cv::IMREAD_COLOR);
            if (!img.empty()) break;
        }
        if (img.empty()) throw UsageError{"cannot read image '" + name + "' (.jpg/.png) in " + dir};
        images.push_back({name, img});
    }
    return images;
}

cv::epf::EdgePreservingParams epfParams(const Options& o, int mode, int d, double t) {
    cv::epf::EdgePreservingParams p;
    p.mode = mode;
    p.windowSize = {d};
    p.threshold = t;
    p.smoothingKernel = o.integer("--smooth-k", 5);
    p.smoothingSigma = o.real("--smooth-sigma", 0.3);
    return p;
}

Method epfMethod(const Options& o, int mode, int d, double t) {
    const std::string label = mode == cv::epf::EPF_MODE_THESIS ? "epf thesis" : "epf default";
    const cv::epf::EdgePreservingParams p = epfParams(o, mode, d, t);
    return {label + " (" + std::to_string(d) + "," + fmt(t, 0) + ")",
            [p](const cv::Mat& in, cv::Mat& out) { cv::epf::edgePreservingFilter(in, out, p); }};
}

std::vector<Method> table1Methods(const Options& o) {
    return {
        {"noisy", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }},
        {"median 3x3", [](const cv::Mat& in, cv::Mat& out) { cv::medianBlur(in, out, 3); }},
        {"bilateral(9,110,5)", [](const cv::Mat& in, cv::Mat& out) { cv::bilateralFilter(in, out, 9, 110, 5); }},
        {"NLM(7,7,7,21)",
         [](const cv::Mat& in, cv::Mat& out) { cv::fastNlMeansDenoisingColored(in, out, 7, 7, 7, 21); }},
        {"Gaussian 5x5 s2",
         [](const cv::Mat& in, cv::Mat& out) {
             cv::GaussianBlur(in, out, {5, 5}, 2);
         }},
        {"ximgproc(9,20)", [](const cv::Mat& in, cv::Mat& out) { cv::ximgproc::edgePreservingFilter(in, out, 9, 20); }},
        epfMethod(o, cv::epf::EPF_MODE_THESIS, o.integer("--thesis-d", 11), o.real("--thesis-t", 10)),
        epfMethod(o, cv::epf::EPF_MODE_THESIS, 5, 50),  // best thesis-mode setting of the --grid table
        epfMethod(o, cv::epf::EPF_MODE_DEFAULT, 5, 20),
        epfMethod(o, cv::epf::EPF_MODE_DEFAULT, o.integer("--default-d", 9), o.real("--default-t", 20)),
    };
}

/** Side-by-side crops (clean | noisy | median | bilateral | epf thesis at the thesis setting | epf default
    rows) with labels, 2x enlarged. */
void saveCrops(const fs::path& file, const cv::Mat& clean, const std::vector<cv::Mat>& results,
               const std::vector<Method>& methods) {
    const int side = std::min({128, clean.rows, clean.cols});
    const cv::Rect roi((clean.cols - side) / 2, (clean.rows - side) / 2, side, side);
    std::vector<cv::Mat> tiles;
    auto addTile = [&](const cv::Mat& img, const std::string& label) {
        cv::Mat tile;
        cv::resize(img(roi), tile, {2 * side, 2 * side}, 0, 0, cv::INTER_NEAREST);
        cv::putText(tile, label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 3);
        cv::putText(tile, label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1);
        tiles.push_back(tile);
    };
    addTile(clean, "clean");
    for (size_t m = 0; m < methods.size(); ++m) {
        const std::string& n = methods[m].name;
        const bool shown = n == "noisy" || n.rfind("median", 0) == 0 || n.rfind("bilateral", 0) == 0 ||
                           n.rfind("epf default", 0) == 0 || n.rfind("epf thesis (11", 0) == 0;
        if (shown) addTile(results[m], n + " " + fmt(epf_protocol::psnr(clean, results[m]), 2) + " dB");
    }
    cv::Mat strip;
    cv::hconcat(tiles, strip);
    cv::imwrite(file.string(), strip);
}

void printTable1(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    const std::vector<Method> methods = table1Methods(o);
    std::vector<std::string> header = {"image"};
    for (const Method& m : methods) header.push_back(m.name);
    Table table(header);
    std::vector<double> sums(methods.size(), 0.0);
    auto isOurs = [&](size_t m) { return methods[m].name.rfind("epf default", 0) == 0; };
    std::vector<int> best(methods.size(), 0);  // images where our row beats every filter that is not ours
    const std::string out = o.str("--out", "");
    for (size_t i = 0; i < images.size(); ++i) {
        const cv::Mat noisy = epf_protocol::addThesisNoise(images[i].clean, seed + i);
        std::vector<std::string> row = {images[i].name + " " + std::to_string(images[i].clean.cols) + "x" +
                                        std::to_string(images[i].clean.rows)};
        std::vector<cv::Mat> results(methods.size());
        std::vector<double> p(methods.size());
        double bestOther = -1e9;
        for (size_t m = 0; m < methods.size(); ++m) {
            methods[m].run(noisy, results[m]);
            p[m] = epf_protocol::psnr(images[i].clean, results[m]);
            sums[m] += p[m];
            row.push_back(fmt(p[m], 2));
            if (!isOurs(m)) bestOther = std::max(bestOther, p[m]);
        }
        for (size_t m = 0; m < methods.size(); ++m)
            if (isOurs(m) && p[m] > bestOther) ++best[m];
        table.add(row);
        if (!out.empty()) saveCrops(fs::path(out) / (images[i].name + "_crops.png"), images[i].clean, results, methods);
    }
    std::vector<std::string> mean = {"**mean**"};
    for (double s : sums) mean.push_back("**" + fmt(s / images.size(), 2) + "**");
    table.add(mean);
    std::cout << "### Thesis 2.3.3 protocol (Gaussian sigma 5 + s&p on one channel of 4 % of pixels), PSNR [dB]\n\n";
    table.print(std::cout);
    std::cout << "\n";
    for (size_t m = 0; m < methods.size(); ++m)
        if (isOurs(m))
            std::cout << methods[m].name << " beats every other filter (strictly higher PSNR) on " << best[m] << " of "
                      << images.size() << " images.\n";
    std::cout << "\n";
}

/** Mean PSNR over images of every setting of a parameter grid; the images are corrupted once. */
struct GridResult {
    std::string setting;
    double meanPsnr;
};

GridResult bestOf(const std::vector<Method>& settings, const std::vector<Image>& images,
                  const std::vector<cv::Mat>& noisy) {
    GridResult best{"", -1e9};
    for (const Method& s : settings) {
        double sum = 0;
        cv::Mat out;
        for (size_t i = 0; i < images.size(); ++i) {
            s.run(noisy[i], out);
            sum += epf_protocol::psnr(images[i].clean, out);
        }
        if (sum / images.size() > best.meanPsnr) best = {s.name, sum / images.size()};
    }
    return best;
}

std::vector<Method> epfGrid(const Options& o, int mode) {
    std::vector<Method> grid;
    const bool quick = o.flag("--quick");
    for (int d : o.intList("--grid-d", quick ? std::vector<int>{9} : std::vector<int>{3, 5, 7, 9, 11, 15}))
        for (double t : o.realList(
                 "--grid-t", quick ? std::vector<double>{20} : std::vector<double>{10, 20, 30, 40, 50, 80, 120, 160}))
            grid.push_back(epfMethod(o, mode, d, t));
    return grid;
}

std::vector<Method> medianGrid(bool quick) {
    std::vector<Method> grid;
    for (int k : quick ? std::vector<int>{3} : std::vector<int>{3, 5, 7})
        grid.push_back(
            {"k=" + std::to_string(k), [k](const cv::Mat& in, cv::Mat& out) { cv::medianBlur(in, out, k); }});
    return grid;
}

std::vector<Method> bilateralGrid(bool quick) {
    std::vector<Method> grid;
    for (int d : quick ? std::vector<int>{9} : std::vector<int>{5, 9, 13})
        for (double sc : quick ? std::vector<double>{110} : std::vector<double>{20, 40, 80, 110, 160})
            for (double ss : quick ? std::vector<double>{5} : std::vector<double>{2, 3, 5})
                grid.push_back(
                    {"d=" + std::to_string(d) + " sc=" + fmt(sc, 0) + " ss=" + fmt(ss, 0),
                     [d, sc, ss](const cv::Mat& in, cv::Mat& out) { cv::bilateralFilter(in, out, d, sc, ss); }});
    return grid;
}

void printTable2(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    const bool quick = o.flag("--quick");
    Table table({"Gaussian sigma", "noisy", "median (best k)", "bilateral (best)", "epf thesis (best d,t)",
                 "epf default (best d,t)", "thesis Table 2.7 EPF"});
    const std::vector<std::pair<double, std::string>> sigmas = {{10, "30.7"}, {30, "23.0"}};
    for (const auto& [sigma, thesisValue] : sigmas) {
        std::vector<cv::Mat> noisy;
        for (size_t i = 0; i < images.size(); ++i)
            noisy.push_back(
                epf_protocol::addThesisNoise(images[i].clean, seed + 1000 * uint64_t(sigma) + i, sigma, 0.0));
        const Method identity{"", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }};
        const GridResult none = bestOf({identity}, images, noisy);
        const GridResult med = bestOf(medianGrid(quick), images, noisy);
        const GridResult bil = bestOf(bilateralGrid(quick), images, noisy);
        const GridResult th = bestOf(epfGrid(o, cv::epf::EPF_MODE_THESIS), images, noisy);
        const GridResult de = bestOf(epfGrid(o, cv::epf::EPF_MODE_DEFAULT), images, noisy);
        table.add({fmt(sigma, 0), fmt(none.meanPsnr, 2), fmt(med.meanPsnr, 2) + " (" + med.setting + ")",
                   fmt(bil.meanPsnr, 2) + " (" + bil.setting + ")", fmt(th.meanPsnr, 2) + " " + th.setting,
                   fmt(de.meanPsnr, 2) + " " + de.setting, thesisValue});
    }
    std::cout << "### Gaussian noise only, mean PSNR [dB] over " << images.size()
              << " images, each filter at its best grid setting\n\n";
    table.print(std::cout);
    std::cout << "\nThesis Table 2.7 was measured on the Berkeley data set, not on these images.\n\n";
}

/** Mean PSNR of both modes over the d x t grid on the table-1 protocol, for tuning. */
void printGrid(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    std::vector<cv::Mat> noisy;
    for (size_t i = 0; i < images.size(); ++i) noisy.push_back(epf_protocol::addThesisNoise(images[i].clean, seed + i));
    const std::vector<int> ds = o.intList("--grid-d", {3, 5, 7, 9, 11, 15});
    const std::vector<double> ts = o.realList("--grid-t", {10, 20, 30, 40, 50, 80, 120, 160});
    for (int mode : {cv::epf::EPF_MODE_THESIS, cv::epf::EPF_MODE_DEFAULT}) {
        std::vector<std::string> header = {mode == cv::epf::EPF_MODE_THESIS ? "thesis d \\ t" : "default d \\ t"};
        for (double t : ts) header.push_back(fmt(t, 0));
        Table table(header);
        for (int d : ds) {
            std::vector<std::string> row = {std::to_string(d)};
            for (double t : ts) row.push_back(fmt(bestOf({epfMethod(o, mode, d, t)}, images, noisy).meanPsnr, 2));
            table.add(row);
        }
        std::cout << "### Tuning grid, thesis 2.3.3 protocol, mean PSNR [dB]\n\n";
        table.print(std::cout);
        std::cout << "\n";
    }
}

// ---- Noise-model tables (issue #18): tune on one set of images, report on another ----

/** One noise model of the model tables. */
struct NoiseModel {
    std::string key, label;
    double sigma;
    epf_protocol::Impulses impulses;
    double fraction;
    bool grey;
    bool thesis;  // addThesisNoise (one channel of 4 % of the pixels + sigma 5)
};

const std::vector<NoiseModel> kModels = {
    {"whole4", "whole-pixel impulses 4 % + Gaussian sigma 5", 5, epf_protocol::Impulses::wholePixel, 0.04, false,
     false},
    {"elem5", "per-element impulses 5 %", 0, epf_protocol::Impulses::perElement, 0.05, false, false},
    {"elem20", "per-element impulses 20 %", 0, epf_protocol::Impulses::perElement, 0.20, false, false},
    {"random10", "random-valued impulses 10 %", 0, epf_protocol::Impulses::randomValued, 0.10, false, false},
    {"grey", "grey: Gaussian sigma 10 + impulses 5 %", 10, epf_protocol::Impulses::perElement, 0.05, true, false},
    {"gauss5", "Gaussian sigma 5", 5, epf_protocol::Impulses::none, 0, false, false},
    {"gauss10", "Gaussian sigma 10", 10, epf_protocol::Impulses::none, 0, false, false},
    {"gauss30", "Gaussian sigma 30", 30, epf_protocol::Impulses::none, 0, false, false},
    {"thesis", "thesis 2.3.3: sigma 5 + impulses on one channel of 4 % of the pixels", 5, epf_protocol::Impulses::none,
     0.04, false, true},
};

cv::Mat corrupt(const NoiseModel& m, const cv::Mat& clean, uint64_t seed) {
    if (m.thesis) return epf_protocol::addThesisNoise(clean, seed, m.sigma, m.fraction);
    return epf_protocol::addImpulseNoise(clean, seed, m.sigma, m.impulses, m.fraction);
}

/** A filter of the model tables with its parameter grid. */
struct Peer {
    std::string name;
    std::vector<Method> grid;
};

template <typename A, typename B, typename Make>
std::vector<Method> grid2(const std::vector<A>& as, const std::vector<B>& bs, Make make) {
    std::vector<Method> g;
    for (const A& a : as)
        for (const B& b : bs) g.push_back(make(a, b));
    return g;
}

std::vector<Method> bilateralSettings(const std::vector<int>& ds, const std::vector<double>& scs,
                                      const std::vector<double>& sss, bool medianFirst) {
    std::vector<Method> g;
    for (int d : ds)
        for (double sc : scs)
            for (double ss : sss)
                g.push_back({"d=" + std::to_string(d) + " sc=" + fmt(sc, 0) + " ss=" + fmt(ss, 0),
                             [d, sc, ss, medianFirst](const cv::Mat& in, cv::Mat& out) {
                                 if (!medianFirst) return cv::bilateralFilter(in, out, d, sc, ss);
                                 cv::Mat m;
                                 cv::medianBlur(in, m, 3);
                                 cv::bilateralFilter(m, out, d, sc, ss);
                             }});
    return g;
}

std::vector<Peer> modelPeers(bool quick) {
    using IV = std::vector<int>;
    using DV = std::vector<double>;
    auto pick = [quick](auto full, auto small) { return quick ? small : full; };
    std::vector<Peer> peers;
    peers.push_back({"noisy", {{"", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }}}});
    std::vector<Method> median;
    for (int k : pick(IV{3, 5}, IV{3}))
        median.push_back(
            {"k=" + std::to_string(k), [k](const cv::Mat& in, cv::Mat& out) { cv::medianBlur(in, out, k); }});
    peers.push_back({"median", median});
    peers.push_back({"bilateral", bilateralSettings(pick(IV{5, 9}, IV{5}), pick(DV{20, 40, 80, 160}, DV{40}),
                                                    pick(DV{2, 5}, DV{2}), false)});
    std::vector<Method> nlm;
    for (double h : pick(DV{5, 10, 20, 30}, DV{10}))
        nlm.push_back({"h=" + fmt(h, 0), [h](const cv::Mat& in, cv::Mat& out) {
                           if (in.channels() == 1)
                               cv::fastNlMeansDenoising(in, out, (float)h, 7, 21);
                           else
                               cv::fastNlMeansDenoisingColored(in, out, (float)h, (float)h, 7, 21);
                       }});
    peers.push_back({"NLM", nlm});
    std::vector<Method> dct;
    for (double sg : pick(DV{5, 10, 20, 40}, DV{10}))
        dct.push_back(
            {"s=" + fmt(sg, 0), [sg](const cv::Mat& in, cv::Mat& out) { cv::xphoto::dctDenoising(in, out, sg, 8); }});
    peers.push_back({"DCT", dct});
    peers.push_back(
        {"guided", grid2(pick(IV{1, 2, 4}, IV{2}), pick(DV{50, 200, 800, 3200}, DV{200}), [](int r, double eps) {
             return Method{"r=" + std::to_string(r) + " eps=" + fmt(eps, 0), [r, eps](const cv::Mat& in, cv::Mat& out) {
                               cv::ximgproc::guidedFilter(in, in, out, r, eps);
                           }};
         })});
    peers.push_back({"median 3 + bilateral", bilateralSettings(pick(IV{5, 9}, IV{5}), pick(DV{20, 40, 80}, DV{40}),
                                                               pick(DV{2, 5}, DV{2}), true)});
    peers.push_back(
        {"epf default", grid2(pick(IV{3, 5, 7, 9}, IV{5}), pick(DV{5, 10, 15, 20, 30, 40, 60, 80, 120, 160}, DV{20}),
                              [](int d, double t) {
                                  return Method{"d=" + std::to_string(d) + " t=" + fmt(t, 0),
                                                [d, t](const cv::Mat& in, cv::Mat& out) {
                                                    cv::epf::edgePreservingFilter(in, out, d, t);
                                                }};
                              })});
    std::vector<Method> autoT;
    for (int d : pick(IV{3, 5, 7, 9}, IV{5}))
        autoT.push_back({"d=" + std::to_string(d), [d](const cv::Mat& in, cv::Mat& out) {
                             cv::epf::edgePreservingFilter(in, out, d, cv::epf::EPF_THRESHOLD_AUTO);
                         }});
    peers.push_back({"epf auto", autoT});
    return peers;
}

std::vector<std::string> nameList(const Options& o, const std::string& key, const std::vector<std::string>& fallback) {
    if (!o.has(key)) return fallback;
    std::vector<std::string> names;
    std::stringstream ss(o.str(key, ""));
    for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
    return names;
}

/** The models named by --models ("all": every model, in table order). */
std::vector<std::string> modelKeys(const Options& o) {
    std::vector<std::string> keys = nameList(o, "--models", {});
    if (keys.size() == 1 && keys[0] == "all") {
        keys.clear();
        for (const NoiseModel& m : kModels) keys.push_back(m.key);
    }
    return keys;
}

std::vector<Image> greyVersions(std::vector<Image> images) {
    for (Image& im : images) cv::cvtColor(im.clean, im.clean, cv::COLOR_BGR2GRAY);
    return images;
}

/** PSNR of one setting on every image. */
std::vector<double> psnrs(const Method& m, const std::vector<Image>& images, const std::vector<cv::Mat>& noisy) {
    std::vector<double> p;
    cv::Mat out;
    for (size_t i = 0; i < images.size(); ++i) {
        m.run(noisy[i], out);
        p.push_back(epf_protocol::psnr(images[i].clean, out));
    }
    return p;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / double(v.size());
}

/** The setting of the grid with the best mean PSNR on the tuning images. */
const Method& tuned(const Peer& peer, const std::vector<Image>& images, const std::vector<cv::Mat>& noisy) {
    size_t best = 0;
    double bestPsnr = -1e9;
    for (size_t k = 0; k < peer.grid.size() && peer.grid.size() > 1; ++k) {
        const double p = mean(psnrs(peer.grid[k], images, noisy));
        if (p > bestPsnr) bestPsnr = p, best = k;
    }
    return peer.grid[best];
}

std::vector<cv::Mat> corruptAll(const NoiseModel& m, const std::vector<Image>& images, uint64_t seed) {
    std::vector<cv::Mat> noisy;
    for (size_t i = 0; i < images.size(); ++i) noisy.push_back(corrupt(m, images[i].clean, seed + i));
    return noisy;
}

void printModels(const Options& o, const std::string& dir, uint64_t seed) {
    const bool quick = o.flag("--quick");
    std::vector<std::string> tuneNames =
        nameList(o, "--tune-images", {"apple", "building", "butterfly", "fruits", "home"});
    std::vector<std::string> reportNames =
        nameList(o, "--report-images", {"baboon", "orange", "messi5", "board", "aero1", "leuvenA", "squirrel_cls"});
    std::vector<std::string> greyNames = nameList(
        o, "--grey-report-images",
        {"baboon", "orange", "messi5", "board", "aero1", "leuvenA", "squirrel_cls", "aero3", "stuff", "smarties"});
    if (quick) tuneNames.resize(1), reportNames.resize(1), greyNames.resize(1);
    const std::vector<Image> tuneColour = loadImages(dir, tuneNames), reportColour = loadImages(dir, reportNames);
    const std::vector<Image> tuneGrey = greyVersions(tuneColour), reportGrey = greyVersions(loadImages(dir, greyNames));
    const std::vector<std::string> keys = modelKeys(o);
    std::vector<Peer> peers = modelPeers(quick);
    if (o.flag("--fast-peers"))  // tuning runs of our filter: without the slow peers (NLM, DCT)
        peers.erase(std::remove_if(peers.begin(), peers.end(),
                                   [](const Peer& p) { return p.name == "NLM" || p.name == "DCT"; }),
                    peers.end());
    if (o.flag("--slow-peers"))  // only the slow peers (NLM, DCT) next to the epf rows, to run separately
        peers.erase(std::remove_if(peers.begin(), peers.end(),
                                   [](const Peer& p) {
                                       return p.name != "noisy" && p.name != "NLM" && p.name != "DCT" &&
                                              p.name.rfind("epf", 0) != 0;
                                   }),
                    peers.end());
    if (o.flag("--epf-only"))
        peers.erase(std::remove_if(peers.begin(), peers.end(),
                                   [](const Peer& p) { return p.name != "noisy" && p.name.rfind("epf", 0) != 0; }),
                    peers.end());
    std::vector<std::string> header = {"noise model"};
    for (const Peer& p : peers) header.push_back(p.name);
    header.insert(header.end(), {"auto - default [dB]", "epf default best on"});
    Table table(header);
    for (size_t mi = 0; mi < keys.size(); ++mi) {
        const auto it =
            std::find_if(kModels.begin(), kModels.end(), [&](const NoiseModel& m) { return m.key == keys[mi]; });
        if (it == kModels.end()) throw UsageError{"option --models: unknown model '" + keys[mi] + "'"};
        const NoiseModel& m = *it;
        const std::vector<Image>& tune = m.grey ? tuneGrey : tuneColour;
        const std::vector<Image>& report = m.grey ? reportGrey : reportColour;
        const uint64_t modelSeed = seed + 100000ull * uint64_t(it - kModels.begin() + 1);
        const std::vector<cv::Mat> tuneNoisy = corruptAll(m, tune, modelSeed),
                                   reportNoisy = corruptAll(m, report, modelSeed + 500);
        std::vector<std::string> row = {m.label};
        std::vector<std::vector<double>> results;
        for (const Peer& p : peers) {
            const Method& chosen = tuned(p, tune, tuneNoisy);
            results.push_back(psnrs(chosen, report, reportNoisy));
            row.push_back(fmt(mean(results.back()), 2) + (chosen.name.empty() ? "" : " (" + chosen.name + ")"));
            std::cerr << m.key << " " << p.name << " " << chosen.name << " " << fmt(mean(results.back()), 2) << "\n";
        }
        const size_t ours = peers.size() - 2, autoRow = peers.size() - 1;
        int wins = 0;
        for (size_t i = 0; i < report.size(); ++i) {
            bool best = true;
            for (size_t k = 1; k < ours; ++k) best = best && results[ours][i] > results[k][i];
            wins += best ? 1 : 0;
        }
        row.push_back(fmt(mean(results[autoRow]) - mean(results[ours]), 2));
        row.push_back(std::to_string(wins) + " / " + std::to_string(report.size()));
        table.add(row);
    }
    std::cout << "### Noise models, mean PSNR [dB] on the reporting images, each filter at its best grid setting on "
                 "the tuning images\n\n";
    std::cout << "Tuning images: ";
    for (const Image& im : tuneColour) std::cout << im.name << " ";
    std::cout << "(grey versions for the grey model). Reporting images: ";
    for (const Image& im : reportColour) std::cout << im.name << " ";
    std::cout << "(grey model: ";
    for (const std::string& n : greyNames) std::cout << n << " ";
    std::cout << "in grey).\n\n";
    table.print(std::cout);
    std::cout
        << "\n\"epf default best on\": reporting images where epf default beats every peer (strictly higher PSNR, "
           "epf rows excluded).\n\n";
}

/** Why the automatic threshold misses (--auto-diag): per model and image, the true and the estimated
    noise sigma (root mean square over channels), the automatic tau and the best tau of the epf grid at
    d = --diag-d (5), with both PSNRs. */
void printAutoDiagnosis(const Options& o, const std::string& dir, uint64_t seed) {
    if (!o.has("--models")) throw UsageError{"option --auto-diag needs --models (e.g. --models whole4,elem20)"};
    const int d = o.integer("--diag-d", 5);
    if (d < 1 || d % 2 == 0) throw UsageError{"option --diag-d=" + std::to_string(d) + " must be odd and >= 1"};
    const std::vector<double> taus = {5, 10, 15, 20, 30, 40, 60, 80, 120, 160};
    const std::vector<std::string> tuneNames =
        nameList(o, "--tune-images", {"apple", "building", "butterfly", "fruits", "home"});
    const std::vector<std::string> reportNames = nameList(
        o, "--grey-report-images",
        {"baboon", "orange", "messi5", "board", "aero1", "leuvenA", "squirrel_cls", "aero3", "stuff", "smarties"});
    const std::vector<Image> tune = loadImages(dir, tuneNames), report = loadImages(dir, reportNames);
    Table table({"model", "set", "image", "true sigma", "estimated sigma", "auto tau", "best tau", "PSNR auto",
                 "PSNR best", "auto - best [dB]"});
    for (const std::string& key : modelKeys(o)) {
        const auto it = std::find_if(kModels.begin(), kModels.end(), [&](const NoiseModel& m) { return m.key == key; });
        if (it == kModels.end()) throw UsageError{"option --models: unknown model '" + key + "'"};
        const uint64_t modelSeed = seed + 100000ull * uint64_t(it - kModels.begin() + 1);
        for (int set = 0; set < 2; ++set) {
            std::vector<Image> images = set == 0 ? tune : report;
            if (!it->grey) images.resize(std::min<size_t>(images.size(), set == 0 ? 5 : 7));
            if (it->grey) images = greyVersions(images);
            const std::vector<cv::Mat> noisy = corruptAll(*it, images, modelSeed + (set == 0 ? 0 : 500));
            for (size_t i = 0; i < images.size(); ++i) {
                const std::vector<double> s = cv::epf::estimateNoiseSigma(noisy[i]);
                double ss = 0;
                for (double v : s) ss += v * v;
                cv::Mat out;
                cv::epf::edgePreservingFilter(noisy[i], out, d, cv::epf::EPF_THRESHOLD_AUTO);
                const double pAuto = epf_protocol::psnr(images[i].clean, out);
                double bestTau = 0, pBest = -1e9;
                for (double t : taus) {
                    cv::epf::edgePreservingFilter(noisy[i], out, d, t);
                    const double p = epf_protocol::psnr(images[i].clean, out);
                    if (p > pBest) pBest = p, bestTau = t;
                }
                table.add({key, set == 0 ? "tune" : "report", images[i].name, fmt(it->sigma, 1),
                           fmt(std::sqrt(ss / double(s.size())), 2), fmt(cv::epf::estimateThreshold(noisy[i]), 1),
                           fmt(bestTau, 0), fmt(pAuto, 2), fmt(pBest, 2), fmt(pAuto - pBest, 2)});
            }
        }
    }
    std::cout << "### Automatic threshold per image, d " << d << " (best tau of the grid 5..160)\n\n";
    table.print(std::cout);
    std::cout << "\n";
}

int run(int argc, char** argv) {
    const Options o(argc, argv,
                    {"--data", "--images", "--seed", "--default-d", "--default-t", "--thesis-d", "--thesis-t",
                     "--smooth-k", "--smooth-sigma", "--grid-d", "--grid-t", "--out", "--models", "--tune-images",
                     "--report-images", "--grey-report-images", "--diag-d"},
                    {"--grid", "--no-table2", "--quick", "--fast-peers", "--slow-peers", "--epf-only", "--auto-diag"});
    const char* env = std::getenv("EPF_BENCH_DATA");
    const std::string dir = o.str("--data", env ? env : "/usr/share/doc/opencv-doc/examples/data");
    std::vector<std::string> names = kIssueImages;
    if (o.has("--images")) {
        names.clear();
        std::stringstream ss(o.str("--images", ""));
        for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
    }
    if (o.flag("--quick")) names.resize(1);
    const uint64_t seed = uint64_t(o.integer("--seed", 20231));
    if (o.flag("--auto-diag")) {
        printPreamble(std::cout, o);
        printAutoDiagnosis(o, dir, seed);
        return 0;
    }
    if (o.has("--models")) {
        printPreamble(std::cout, o);
        std::cout << "Images from " << dir << ", seed " << seed << ".\n\n";
        printModels(o, dir, seed);
        return 0;
    }
    const std::vector<Image> images = loadImages(dir, names);
    if (o.has("--out")) fs::create_directories(o.str("--out", ""));

    printPreamble(std::cout, o);
    std::cout << "Images from " << dir << ", seed " << seed << ".\n\n";
    printTable1(o, images, seed);
    if (o.flag("--grid")) printGrid(o, images, seed);
    if (!o.flag("--no-table2")) printTable2(o, images, seed);
    return 0;
}

}  // namespace

int main(int argc, char** argv) { return runMain("epf_quality_2d", argc, argv, run); }
