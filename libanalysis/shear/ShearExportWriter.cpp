// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/shear/ShearExportWriter.h"

#include <cstdio>
#include <stdexcept>

#include "libanalysis/common/TextDecoding.h"

namespace powdertwin::shear {

ExportStyle germanSemicolonStyle() {
  ExportStyle s;
  s.name = "german-semicolon";
  s.language = ExportStyle::Language::German;
  s.encoding = ExportStyle::Encoding::Latin1;
  s.delimiter = ';';
  s.decimalSeparator = ',';
  s.crlf = true;
  s.lidHeight = true;
  return s;
}

ExportStyle englishTabStyle() {
  ExportStyle s;
  s.name = "english-tab";
  s.brackets = false;
  return s;
}

ExportStyle commaKpaMinutesStyle() {
  ExportStyle s;
  s.name = "comma-kpa-min";
  s.encoding = ExportStyle::Encoding::Utf8WithBom;
  s.delimiter = ',';
  s.crlf = true;
  s.brackets = false;
  s.timeUnit = "min";
  s.stressUnit = "kPa";
  return s;
}

ExportStyle forceColumnsStyle() {
  ExportStyle s;
  s.name = "force-columns";
  s.delimiter = ';';
  s.forces = true;
  s.lidHeight = true;
  return s;
}

namespace {

class Writer {
 public:
  explicit Writer(const ExportStyle& s) : s_(s) {}
  std::string number(double v, int decimals) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string out(buf);
    if (out == "-0" || out.rfind("-0.", 0) == 0) {
      bool zero = true;
      for (char c : out)
        if (c >= '1' && c <= '9') zero = false;
      if (zero) out.erase(0, 1);
    }
    if (s_.decimalSeparator != '.')
      for (auto& c : out)
        if (c == '.') c = s_.decimalSeparator;
    return out;
  }
  std::string unit(const std::string& u) const { return s_.brackets ? " [" + u + "]" : " (" + u + ")"; }
  void cell(const std::string& v) {
    if (!first_) line_ += s_.delimiter;
    line_ += v;
    first_ = false;
  }
  void endLine() {
    text_ += line_ + (s_.crlf ? "\r\n" : "\n");
    line_.clear();
    first_ = true;
  }
  std::string finish() const {
    switch (s_.encoding) {
      case ExportStyle::Encoding::Utf8: return text_;
      case ExportStyle::Encoding::Utf8WithBom: return "\xEF\xBB\xBF" + text_;
      case ExportStyle::Encoding::Latin1: return text::utf8ToLatin1(text_);
    }
    return text_;
  }
  bool german() const { return s_.language == ExportStyle::Language::German; }

 private:
  const ExportStyle& s_;
  std::string text_, line_;
  bool first_ = true;
};

double stressFactor(const std::string& unit) {
  if (unit == "Pa") return 1.0;
  if (unit == "kPa") return 1e3;
  throw std::invalid_argument("writer: stress unit must be Pa or kPa");
}

void writeMetadata(Writer& w, const ShearMetadata& md, const ExportStyle& s, bool withArea) {
  if (!s.metadata) return;
  const bool de = w.german();
  auto entry = [&](const std::string& key, const std::string& value) {
    w.cell(key);
    w.cell(value);
    w.endLine();
  };
  if (!md.sample.empty()) entry(de ? "Probe" : "Sample", md.sample);
  if (!md.cell.empty()) entry(de ? "Messzelle" : "Cell", md.cell);
  if (!md.date.empty()) entry(de ? "Datum" : "Date", md.date);
  if (md.preshearNormalStress)
    entry((de ? "Anscherspannung" : "Pre-shear normal stress") + w.unit(s.stressUnit),
          w.number(*md.preshearNormalStress / stressFactor(s.stressUnit), s.stressUnit == "Pa" ? 0 : 3));
  if (md.bulkDensity) entry((de ? "Schüttdichte" : "Bulk density") + w.unit("kg/m³"), w.number(*md.bulkDensity, 1));
  if (withArea) {
    if (!md.shearArea) throw std::invalid_argument("writer: force columns need the shear area in the metadata");
    entry((de ? "Scherfläche" : "Shear area") + w.unit("cm²"), w.number(*md.shearArea * 1e4, 3));
  }
  for (const auto& [k, v] : md.other) entry(k, v);
  w.endLine();
}

}  // namespace

std::string writeShearSeries(const ShearSeries& series, const ExportStyle& s) {
  Writer w(s);
  writeMetadata(w, series.metadata, s, s.forces || (s.shearArea && series.metadata.shearArea));
  const bool de = w.german();
  const double tf = s.timeUnit == "min" ? 60.0 : 1.0;
  const double sf = stressFactor(s.stressUnit);
  const int td = s.timeUnit == "min" ? 5 : 2, sd = s.stressUnit == "Pa" ? 1 : 4;
  const bool height = s.lidHeight && series.lidHeight.size() == series.size();
  const bool phase = s.phaseColumn && series.phase.size() == series.size();
  w.cell((de ? "Zeit" : "Time") + w.unit(s.timeUnit));
  if (s.forces) {
    w.cell((de ? "Normalkraft" : "Normal force") + w.unit("N"));
    w.cell((de ? "Scherkraft" : "Shear force") + w.unit("N"));
  } else {
    w.cell((de ? "Normalspannung" : "Normal stress") + w.unit(s.stressUnit));
    w.cell((de ? "Schubspannung" : "Shear stress") + w.unit(s.stressUnit));
  }
  if (height) w.cell((de ? "Höhe" : "Lid height") + w.unit("mm"));
  if (phase) w.cell(de ? "Schritt" : "Phase");
  w.endLine();
  const double area = series.metadata.shearArea.value_or(1.0);
  for (std::size_t i = 0; i < series.size(); ++i) {
    w.cell(w.number(series.time[i] / tf, td));
    if (s.forces) {
      w.cell(w.number(series.normalStress[i] * area, 5));
      w.cell(w.number(series.shearStress[i] * area, 5));
    } else {
      w.cell(w.number(series.normalStress[i] / sf, sd));
      w.cell(w.number(series.shearStress[i] / sf, sd));
    }
    if (height) w.cell(w.number(series.lidHeight[i] * 1e3, 4));
    if (phase) {
      const ShearPhase p = series.phase[i];
      w.cell(p == ShearPhase::PreShear ? (de ? "Anscheren" : "preshear")
                                       : p == ShearPhase::ShearToFailure ? (de ? "Abscheren" : "shear") : "");
    }
    w.endLine();
  }
  return w.finish();
}

std::string writeShearPointsTable(const std::vector<ShearPoints>& loci, const ShearMetadata& md, const ExportStyle& s) {
  Writer w(s);
  writeMetadata(w, md, s, false);
  const bool de = w.german();
  const double sf = stressFactor(s.stressUnit);
  const int sd = s.stressUnit == "Pa" ? 1 : 4;
  // Latin-1 has no Greek letters: such files spell them out.
  const bool greek = s.encoding != ExportStyle::Encoding::Latin1;
  const std::string sg = greek ? "σ" : "sigma", ta = greek ? "τ" : "tau";
  w.cell(de ? "Messung" : "Test");
  w.cell(sg + (de ? "_an" : "_pre") + w.unit(s.stressUnit));
  w.cell(ta + (de ? "_an" : "_pre") + w.unit(s.stressUnit));
  w.cell(sg + (de ? "_ab" : "_sh") + w.unit(s.stressUnit));
  w.cell(ta + (de ? "_ab" : "_sh") + w.unit(s.stressUnit));
  w.cell(ta + (de ? "_ab,st" : "_steady") + w.unit(s.stressUnit));
  w.endLine();
  for (std::size_t l = 0; l < loci.size(); ++l) {
    for (const auto& p : loci[l].points) {
      w.cell(std::to_string(l + 1));
      w.cell(w.number(p.preshear.sigma / sf, sd));
      w.cell(w.number(p.preshear.tau / sf, sd));
      w.cell(w.number(p.sigma / sf, sd));
      w.cell(w.number(p.tauPeak / sf, sd));
      w.cell(p.hasSteady ? w.number(p.tauSteady / sf, sd) : std::string());
      w.endLine();
    }
  }
  return w.finish();
}

}  // namespace powdertwin::shear
