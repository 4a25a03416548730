// gimbal_demo tests: checks the demo's screenshots by counting pixels (stb_image, no other deps).
//   png_check colours FILE X0 [W H]   the scene (columns >= X0) is not blank and shows red, green and
//                                     blue ring pixels; optional exact size check
//   png_check highlight FILE X0       the yellow lock highlight is visible in the scene
//   png_check differ A B [PERCENT]    same size, and at least PERCENT (default 2) % of the pixels differ
// Prints the counts it measured; exit 0 pass, 1 fail, 2 usage/IO error.
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

namespace {

struct image {
  int w = 0, h = 0;
  unsigned char* px = nullptr;
  ~image() { stbi_image_free(px); }
  bool load(const char* path) {
    int n = 0;
    px = stbi_load(path, &w, &h, &n, 3);
    if (!px) std::fprintf(stderr, "png_check: cannot read %s: %s\n", path, stbi_failure_reason());
    return px != nullptr;
  }
  const unsigned char* at(int x, int y) const {
    return px + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
  }
};

struct counts {
  long red = 0, green = 0, blue = 0, yellow = 0, background = 0, total = 0;
  std::size_t distinct = 0;
};

counts count(const image& im, int x0) {
  counts c;
  std::set<unsigned> colours;
  for (int y = 0; y < im.h; ++y)
    for (int x = x0; x < im.w; ++x) {
      const unsigned char* p = im.at(x, y);
      const int r = p[0], g = p[1], b = p[2];
      ++c.total;
      if (colours.size() < 100000) colours.insert(static_cast<unsigned>(r << 16 | g << 8 | b));
      if (r >= 120 && r > g + 60 && r > b + 60) ++c.red;
      if (g >= 110 && g > r + 50 && g > b + 40) ++c.green;
      if (b >= 140 && b > r + 60 && b > g + 30) ++c.blue;
      if (r >= 200 && g >= 160 && b <= 100) ++c.yellow;
      if (std::abs(r - 27) <= 6 && std::abs(g - 29) <= 6 && std::abs(b - 37) <= 6) ++c.background;
    }
  c.distinct = colours.size();
  return c;
}

int usage() {
  std::fprintf(stderr, "usage: png_check colours FILE X0 [W H] | highlight FILE X0 | differ A B [PERCENT]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  if (cmd == "colours" || cmd == "highlight") {
    if (argc < 4) return usage();
    image im;
    if (!im.load(argv[2])) return 2;
    const int x0 = std::atoi(argv[3]);
    if (argc >= 6 && (im.w != std::atoi(argv[4]) || im.h != std::atoi(argv[5]))) {
      std::printf("png_check: FAIL size %dx%d, expected %sx%s\n", im.w, im.h, argv[4], argv[5]);
      return 1;
    }
    if (x0 < 0 || x0 >= im.w) return usage();
    const counts c = count(im, x0);
    std::printf("png_check: %s %dx%d scene pixels=%ld red=%ld green=%ld blue=%ld yellow=%ld background=%ld distinct=%zu\n",
                argv[2], im.w, im.h, c.total, c.red, c.green, c.blue, c.yellow, c.background, c.distinct);
    const long need = c.total / 400;  // each colour on at least 0.25% of the scene
    bool ok = c.distinct >= 64 && c.background < c.total * 98 / 100;
    if (cmd == "colours")
      ok = ok && c.red >= need && c.green >= need && c.blue >= need;
    else
      ok = ok && c.yellow >= need;
    std::printf("png_check: %s\n", ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
  }
  if (cmd == "differ") {
    if (argc < 4) return usage();
    image a, b;
    if (!a.load(argv[2]) || !b.load(argv[3])) return 2;
    if (a.w != b.w || a.h != b.h) {
      std::printf("png_check: FAIL sizes differ (%dx%d vs %dx%d)\n", a.w, a.h, b.w, b.h);
      return 1;
    }
    long differ = 0;
    for (int y = 0; y < a.h; ++y)
      for (int x = 0; x < a.w; ++x) {
        const unsigned char *p = a.at(x, y), *q = b.at(x, y);
        if (std::abs(p[0] - q[0]) > 24 || std::abs(p[1] - q[1]) > 24 || std::abs(p[2] - q[2]) > 24) ++differ;
      }
    const long total = static_cast<long>(a.w) * a.h;
    const double percent = argc >= 5 ? std::atof(argv[4]) : 2.0;
    const bool ok = 100.0 * static_cast<double>(differ) >= percent * static_cast<double>(total);
    std::printf("png_check: %ld of %ld pixels differ (%.1f%%): %s\n", differ, total,
                100.0 * static_cast<double>(differ) / static_cast<double>(total), ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
  }
  return usage();
}
