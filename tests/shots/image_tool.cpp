// drape_image_tool: the screenshot tests' image checks, on the one comparison policy in
// tests/shots/image_compare.cpp.
//   compare GOLDEN ACTUAL DIFF   exit 0 when ACTUAL matches GOLDEN within golden_tolerance();
//                                else writes DIFF (differences in red) and exits 1
//   stats IMAGE R G B MIN_VARIANCE MIN_PIXELS
//                                exit 0 when the luma variance and the count of pixels with
//                                the hue of (R, G, B) (0..1) reach the minimums: "not blank"
// Exit 2 for unreadable input.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "image_compare.h"

using namespace drape;

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: drape_image_tool compare GOLDEN ACTUAL DIFF\n"
                 "       drape_image_tool stats IMAGE R G B MIN_VARIANCE MIN_PIXELS\n");
    return 2;
}

int compare(const std::string& golden, const std::string& actual, const std::string& diff_path) {
    auto e = read_png(golden);
    if (!e) { std::fprintf(stderr, "%s\n", e.error().c_str()); return 2; }
    auto a = read_png(actual);
    if (!a) { std::fprintf(stderr, "%s\n", a.error().c_str()); return 2; }
    const CompareTolerance tol = golden_tolerance();
    CompareResult r = compare_images(e.value(), a.value(), tol);
    if (!r.same_size) {
        std::printf("size differs: golden %dx%d, actual %dx%d\n", e.value().width,
                    e.value().height, a.value().width, a.value().height);
        return 1;
    }
    std::printf("%lld of %lld pixels differ by more than %d (allowed %.3f%%), max channel diff %d\n",
                r.differing, r.total, tol.channel, tol.max_fraction * 100.0, r.max_channel_diff);
    if (r.pass) return 0;
    Status s = write_png_atomic(diff_path, r.diff);
    if (!s.ok()) std::fprintf(stderr, "%s\n", s.error.c_str());
    return 1;
}

int stats(const std::string& path, const float probe[3], double min_variance, long long min_pixels) {
    auto img = read_png(path);
    if (!img) { std::fprintf(stderr, "%s\n", img.error().c_str()); return 2; }
    ImageStats s = image_stats(img.value(), probe);
    std::printf("%s: %dx%d, luma variance %.1f (min %.1f), %lld pixels of the probe hue (min %lld)\n",
                path.c_str(), img.value().width, img.value().height, s.luma_variance, min_variance,
                s.near_color, min_pixels);
    return s.luma_variance >= min_variance && s.near_color >= min_pixels ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    const std::string cmd = argv[1];
    if (cmd == "compare" && argc == 5) return compare(argv[2], argv[3], argv[4]);
    if (cmd == "stats" && argc == 8) {
        const float probe[3] = {std::strtof(argv[3], nullptr), std::strtof(argv[4], nullptr),
                                std::strtof(argv[5], nullptr)};
        return stats(argv[2], probe, std::strtod(argv[6], nullptr), std::atoll(argv[7]));
    }
    return usage();
}
