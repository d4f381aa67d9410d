// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/CalibrationReport.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"

namespace powdertwin::calibration {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, const char* format = "%.3g") {
  if (!std::isfinite(v)) return "&ndash;";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::filesystem::path writeCalibrationReport(const std::filesystem::path& folder, const std::string& title,
                                             const CalibrationResult& r, const std::vector<ConditionCheck>& speeds) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}"
       "td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}th{background:#eee}"
       "td:first-child{text-align:left}.speeds img{width:300px}</style></head><body>\n"
    << "<h1>" << escape(title) << "</h1>\n<p>" << r.simulations << " simulations, " << r.trials.size()
    << " candidates, " << num(r.wallSeconds, "%.0f") << " s; objective " << num(r.startObjective) << " at the start, "
    << num(r.objective) << " calibrated. " << escape(std::string(kProgramName) + " " + kVersion) << "</p>\n";
  h << "<h2>Calibrated values (95 % intervals)</h2>\n<table><tr><th>parameter</th><th>start</th><th>calibrated</th>"
       "<th>low</th><th>high</th></tr>\n";
  for (const auto& e : r.estimates)
    h << "<tr><td>" << escape(e.name) << (e.atBound ? " (at a bound)" : "") << "</td><td>" << num(e.start, "%.4g")
      << "</td><td>" << num(e.value, "%.4g") << "</td><td>" << num(e.low, "%.4g") << "</td><td>" << num(e.high, "%.4g")
      << "</td></tr>\n";
  h << "</table>\n";
  if (!r.warnings.empty()) {
    h << "<h2>Warnings</h2><ul>\n";
    for (const auto& w : r.warnings) h << "<li>" << escape(w) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2>Every speed, simulated with the calibrated set</h2>\n<p>Overlays: the thresholded photograph "
       "(light gray) and the simulation's thresholded residence picture (black).</p>\n"
    << "<table class=\"speeds\"><tr><th>measurement</th><th>rpm</th><th></th><th>image difference (mm&sup2;)</th>"
       "<th>centroid shift (mm)</th><th>angle difference (deg)</th><th>overlay</th></tr>\n";
  for (const auto& s : speeds) {
    char name[64];
    std::snprintf(name, sizeof name, "overlay_%grpm.png", s.rpm);
    bool image = false;
    if (!s.overlay.empty()) {
      std::vector<uchar> png;
      if (cv::imencode(".png", s.overlay, png)) {
        writeTextAtomically(folder / name, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        image = true;
      }
    }
    h << "<tr><td>" << escape(s.label) << "</td><td>" << num(s.rpm, "%g") << "</td><td>"
      << (s.fitted ? "fitted" : "held out") << "</td><td>" << num(s.imageDifferenceMm2, "%.0f") << "</td><td>"
      << num(s.centroidShiftMm, "%.2f") << "</td><td>" << num(s.angleDifferenceDeg, "%+.2f") << "</td><td>";
    if (image) h << "<img src=\"" << name << "\" alt=\"overlay at " << num(s.rpm, "%g") << " rpm\">";
    if (s.failed) h << "not simulated: " << escape(s.error);
    for (const auto& w : s.warnings) h << "<br>" << escape(w);
    h << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  const auto page = folder / "report.html";
  writeTextAtomically(page, h.str());
  return page;
}

}  // namespace powdertwin::calibration
