// gimbal_demo: command line and script parsing.
#include "cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace gimbal_demo {

const char* mode_name(demo_mode m) noexcept { return m == demo_mode::gimbal ? "gimbal" : "interpolate"; }

bool parse_mode(const std::string& s, demo_mode& m) {
  if (s == "gimbal")
    m = demo_mode::gimbal;
  else if (s == "interpolate")
    m = demo_mode::interpolate;
  else
    return false;
  return true;
}

const char* usage() noexcept {
  return "usage: gimbal_demo [--order NAME] [--angles A0,A1,A2] [--mode gimbal|interpolate] [--size WxH] "
         "[--frames N] [--screenshot FILE.png] [--script FILE] [--timing]";
}

bool parse_number(const std::string& s, real& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const real v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

namespace {
bool parse_int(const std::string& s, long lo, long hi, int& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size() || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}
}  // namespace

bool parse_angles(const std::string& s, angles_deg& out) {
  angles_deg a{};
  std::size_t start = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t comma = s.find(',', start);
    const bool last = i == 2;
    if (last != (comma == std::string::npos)) return false;
    const std::string part = s.substr(start, last ? std::string::npos : comma - start);
    if (!parse_number(part, a[i])) return false;
    start = comma + 1;
  }
  out = a;
  return true;
}

std::string format_angle(real a) {
  char buf[64];
  real r = std::round(a * 1000) / 1000;
  if (r == 0) r = 0;  // no "-0"
  std::snprintf(buf, sizeof buf, "%.3f", r);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

bool parse_options(int argc, char** argv, options& out, std::string& error) {
  options o;
  std::string order_error;
  if (!parse_convention("ZYX", o.conv, order_error)) return false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    bool has_value = false;
    const std::size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    auto need = [&](const char* what) {
      if (has_value) return true;
      if (i + 1 >= argc) {
        error = arg + " needs " + what;
        return false;
      }
      value = argv[++i];
      return true;
    };
    if (arg == "--help" || arg == "-h") {
      error = usage();
      return false;
    }
    if (arg == "--timing") {
      o.timing = true;
    } else if (arg == "--order") {
      if (!need("an axis sequence such as ZYX or zyx")) return false;
      if (!parse_convention(value, o.conv, error)) return false;
    } else if (arg == "--angles") {
      if (!need("three angles in degrees, A0,A1,A2")) return false;
      if (!parse_angles(value, o.angles)) {
        error = "--angles '" + value + "': expected three numbers in degrees, A0,A1,A2";
        return false;
      }
    } else if (arg == "--mode") {
      if (!need("gimbal or interpolate")) return false;
      if (!parse_mode(value, o.mode)) {
        error = "--mode '" + value + "': expected gimbal or interpolate";
        return false;
      }
    } else if (arg == "--size") {
      if (!need("WxH")) return false;
      const std::size_t x = value.find('x');
      if (x == std::string::npos || !parse_int(value.substr(0, x), 64, 8192, o.width) ||
          !parse_int(value.substr(x + 1), 64, 8192, o.height)) {
        error = "--size '" + value + "': expected WxH, e.g. 1280x720 (64..8192)";
        return false;
      }
    } else if (arg == "--frames") {
      if (!need("a frame count")) return false;
      if (!parse_int(value, 1, 100000000, o.frames)) {
        error = "--frames '" + value + "': expected a positive integer";
        return false;
      }
    } else if (arg == "--screenshot") {
      if (!need("a file name")) return false;
      o.screenshot = value;
    } else if (arg == "--script") {
      if (!need("a file name")) return false;
      o.script = value;
    } else {
      error = "unknown argument '" + std::string(argv[i]) + "'; " + usage();
      return false;
    }
  }
  out = o;
  return true;
}

bool load_script(const std::string& path, std::vector<command>& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read script '" + path + "'";
    return false;
  }
  std::vector<command> cmds;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::size_t hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    command c;
    c.line = line;
    if (!(words >> c.verb)) continue;
    for (std::string w; words >> w;) c.args.push_back(w);
    auto fail = [&](const std::string& why) {
      error = path;
      error += ':' + std::to_string(line) + ": ";
      error += why;
      return false;
    };
    const std::size_t n = c.args.size();
    real num = 0;
    int count = 0;
    convention conv;
    angles_deg a{};
    demo_mode m{};
    std::string e;
    if (c.verb == "order") {
      if (n != 1 || !parse_convention(c.args[0], conv, e)) return fail(n != 1 ? "order NAME" : e);
    } else if (c.verb == "angles") {
      if (n != 1 || !parse_angles(c.args[0], a)) return fail("angles A0,A1,A2 (degrees)");
    } else if (c.verb == "angle") {
      if (n != 2 || !parse_int(c.args[0], 0, 2, count) || !parse_number(c.args[1], num))
        return fail("angle I DEGREES (I = 0, 1, 2)");
    } else if (c.verb == "mode") {
      if (n != 1 || !parse_mode(c.args[0], m)) return fail("mode gimbal|interpolate");
    } else if (c.verb == "time") {
      if (n != 1 || !parse_number(c.args[0], num)) return fail("time T");
    } else if (c.verb == "camera") {
      real b = 0, d = 0;
      if (n != 3 || !parse_number(c.args[0], num) || !parse_number(c.args[1], b) || !parse_number(c.args[2], d) || d <= 0)
        return fail("camera YAW PITCH DISTANCE");
    } else if (c.verb == "key") {
      if (n != 1) return fail("key NAME");
    } else if (c.verb == "frames") {
      if (n != 1 || !parse_int(c.args[0], 1, 1000000, count)) return fail("frames N");
    } else if (c.verb == "shot") {
      if (n != 1) return fail("shot FILE.png");
    } else if (c.verb == "play" || c.verb == "pause" || c.verb == "quit") {
      if (n != 0) return fail(c.verb + " takes no argument");
    } else {
      return fail("unknown command '" + c.verb + "'");
    }
    cmds.push_back(c);
  }
  out = cmds;
  return true;
}

}  // namespace gimbal_demo
