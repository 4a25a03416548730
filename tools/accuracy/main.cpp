// accuracy_table: runs every registered function family (report.hpp) and writes the markdown
// table of worst and median errors, in eps, of orient, GLM and Eigen against the 113-bit reference.
//
//   accuracy_table [--output FILE] [--samples N] [--command TEXT]
//
// --output   where to write the markdown (default: standard output)
// --samples  random samples per input set (default 2000; enumerated sets have their own size)
// --command  the command line to quote in the document as "how it was produced"
#include <glm/detail/setup.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "report.hpp"

#ifndef ORIENT_ACCURACY_COMPILER
#define ORIENT_ACCURACY_COMPILER "unknown compiler"
#endif
#ifndef ORIENT_ACCURACY_FLAGS
#define ORIENT_ACCURACY_FLAGS "unknown flags"
#endif

namespace {

std::string format_error(double e) {
  if (!std::isfinite(e)) return "inf";
  char buf[32];
  if (e < 100)
    std::snprintf(buf, sizeof buf, "%.2f", e);
  else
    std::snprintf(buf, sizeof buf, "%.2g", e);
  return buf;
}

std::string format_cell(const accuracy::cell& c) {
  if (!c.present) return "—";
  return format_error(c.worst) + " / " + format_error(c.median);
}

/// Markdown table cells must not contain '|'.
std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|')
      out += "\\|";
    else
      out += ch;
  }
  return out;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
#if defined(_WIN32)
  gmtime_s(&tm, &now);
#else
  gmtime_r(&now, &tm);
#endif
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

void write_markdown(std::ostream& out, const accuracy::report& r, const std::string& command, std::size_t samples,
                    double seconds) {
  out << "# orient accuracy\n\n"
      << "<!-- GENERATED FILE: written by tools/accuracy (accuracy_table). Do not edit by hand; regenerate with\n"
      << "     cmake --build <build-dir> --target accuracy_doc -->\n\n"
      << "This table is **generated, not typed by hand**: `accuracy_table` (tools/accuracy/) measures every\n"
      << "function against a 113-bit reference (boost::multiprecision `cpp_bin_float_quad`, tests/reference/)\n"
      << "with the same cases and error metrics that the accuracy-contract tests (tests/accuracy_*.cpp) assert on.\n\n"
      << "- Command: `" << command << "`\n"
      << "- Compiler: " << ORIENT_ACCURACY_COMPILER << " (`" << __VERSION__ << "`), build " << ORIENT_ACCURACY_FLAGS << "\n"
      << "- Date: " << utc_now() << ", run time " << static_cast<long>(std::lround(seconds)) << " s\n"
      << "- Peers: GLM " << GLM_VERSION_MAJOR << "." << GLM_VERSION_MINOR << "." << GLM_VERSION_PATCH << "."
      << GLM_VERSION_REVISION << ", Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
      << ", same compiler and flags\n"
      << "- Samples: " << samples << " per random input set (fewer for the polar-decomposition rows), seeded, "
      << "so every run measures the same inputs; enumerated sets (cube rotations, coordinate axes) have their own size `n`\n\n"
      << "Each cell is **worst / median** error in units of eps of the column's type (float: 2^-23 ~ 1.19e-7,\n"
      << "double: 2^-52 ~ 2.22e-16). `inf` means a NaN, infinite or zero result. `—` means the peer has no such\n"
      << "function. Inputs are exact values rounded once to the tested type; the reference is computed from the\n"
      << "rounded input (what the function actually receives). \"+-q\" sets contain q and -q; \"|q| off by 2 eps\"\n"
      << "sets contain quaternions scaled by 1 + k eps. Errors are rotation angles unless the metric says otherwise\n"
      << "(element: max abs matrix element difference; relative: abs(r - e) / abs(e); unit: abs(abs(q) - 1)).\n";
  // Summary: per function and metric, the worst case over all its input sets.
  out << "\n## Summary: worst case over all input sets\n\n"
      << "Worst error in eps over every input set of the function (details and medians in the sections below).\n\n"
      << "| function | metric | orient float | GLM float | Eigen float | orient double | GLM double | Eigen double |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const accuracy::section& s : r.sections()) {
    std::vector<std::string> metrics;
    for (const accuracy::row& row : s.rows)
      if (std::find(metrics.begin(), metrics.end(), row.metric) == metrics.end()) metrics.push_back(row.metric);
    for (const std::string& metric : metrics) {
      out << "| " << escape(s.function) << " | " << escape(metric);
      for (int t = 0; t < 2; ++t)
        for (int i = 0; i < 3; ++i) {
          bool present = false;
          double worst = 0;
          for (const accuracy::row& row : s.rows)
            if (row.metric == metric && row.cells[t][i].present) {
              present = true;
              worst = std::max(worst, row.cells[t][i].worst);
            }
          out << " | " << (present ? format_error(worst) : std::string("—"));
        }
      out << " |\n";
    }
  }
  for (const accuracy::section& s : r.sections()) {
    out << "\n## " << s.function << "\n\n"
        << "Contract: " << s.bound << ".  \n"
        << "Peers: " << s.peers << ".\n\n"
        << "| inputs | metric | n | orient float | GLM float | Eigen float | orient double | GLM double | Eigen double |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (const accuracy::row& row : s.rows) {
      const std::size_t n = row.cells[0][accuracy::orient_impl].present ? row.cells[0][accuracy::orient_impl].n
                                                                        : row.cells[1][accuracy::orient_impl].n;
      out << "| " << escape(row.inputs) << " | " << escape(row.metric) << " | " << n;
      for (int t = 0; t < 2; ++t)
        for (int i = 0; i < 3; ++i) out << " | " << format_cell(row.cells[t][i]);
      out << " |\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, command = "accuracy_table";
  std::size_t samples = 2000;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--output" && i + 1 < argc)
      output = argv[++i];
    else if (arg == "--samples" && i + 1 < argc)
      samples = static_cast<std::size_t>(std::strtoul(argv[++i], nullptr, 10));
    else if (arg == "--command" && i + 1 < argc)
      command = argv[++i];
    else {
      std::cerr << "usage: accuracy_table [--output FILE] [--samples N] [--command TEXT]\n";
      return 2;
    }
  }
  std::vector<accuracy::family> fams = accuracy::families();
  std::stable_sort(fams.begin(), fams.end(),
                   [](const accuracy::family& a, const accuracy::family& b) { return a.order < b.order; });

  const auto start = std::chrono::steady_clock::now();
  accuracy::report r;
  for (const accuracy::family& f : fams) {
    const auto t0 = std::chrono::steady_clock::now();
    f.run(r, samples);
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    std::cerr << "accuracy_table: " << f.name << ": " << dt.count() << " s\n";
  }
  const std::chrono::duration<double> total = std::chrono::steady_clock::now() - start;

  if (output.empty()) {
    write_markdown(std::cout, r, command, samples, total.count());
  } else {
    std::ostringstream text;
    write_markdown(text, r, command, samples, total.count());
    std::ofstream file(output);
    if (!(file << text.str())) {
      std::cerr << "accuracy_table: cannot write " << output << "\n";
      return 1;
    }
    std::cerr << "accuracy_table: wrote " << output << "\n";
  }
  return 0;
}
