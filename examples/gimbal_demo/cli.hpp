// gimbal_demo: command line and --script parsing (no window needed, so errors come before any GL).
#pragma once

#include "orientation.hpp"

#include <string>
#include <vector>

namespace gimbal_demo {

enum class demo_mode { gimbal, interpolate };
const char* mode_name(demo_mode m) noexcept;
bool parse_mode(const std::string& s, demo_mode& m);

struct options {
  convention conv;  // default ZYX (yaw, pitch, roll about moving axes)
  angles_deg angles{30, 20, 10};
  demo_mode mode = demo_mode::gimbal;
  int width = 1280, height = 720;
  int frames = -1;         // -1: run until closed
  std::string screenshot;  // written from the last frame
  std::string script;
  bool timing = false;  // print frame times to stderr at exit
};

/// One --script command. Commands (one per line, '#' starts a comment):
///   order NAME | angles A0,A1,A2 | angle I DEGREES | mode gimbal|interpolate |
///   time T (interpolation time in key units, pauses the animation) | play | pause |
///   camera YAW PITCH DISTANCE | key NAME (a keyboard shortcut, e.g. w, shift+o, escape) |
///   frames N (render N frames) | shot FILE.png | quit
struct command {
  std::string verb;
  std::vector<std::string> args;
  int line = 0;
};

/// Parses argv; false with a one-line message in `error` (usage problems).
bool parse_options(int argc, char** argv, options& out, std::string& error);
/// Reads and validates a script file; false with "FILE:LINE: message".
bool load_script(const std::string& path, std::vector<command>& out, std::string& error);
bool parse_angles(const std::string& s, angles_deg& out);
bool parse_number(const std::string& s, real& out);
const char* usage() noexcept;

/// Formats an angle for the state line: up to 3 decimals, no trailing zeros ("30", "-12.5").
std::string format_angle(real a);

}  // namespace gimbal_demo
