// SPDX-License-Identifier: Apache-2.0
// render_lab_footage: renders a LIGGGHTS/LAMMPS drum dump the way a lab camera films the drum,
// for the closed-loop sample data (tools/recipes/drum/make_loop_data.sh, data/drum/README.md).
// Deliberately not the twin's virtual camera (libanalysis/drum/DrumCamera): its own geometry
// (448 x 448 px, the drum off the image centre), shaded spheres lit from the upper left with
// specular highlights, a back light that falls off radially (vignetting), a dark rim and a
// lighter mount ring with bolts around it, a bluish-gray powder in colour, sensor noise and blur.
// A diagnosis that works on these frames therefore measures physics, not a shared renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgproc.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/export/EngineDump.h"

namespace {

struct Look {
  cv::Size image{448, 448};
  double cx = 231.0, cy = 214.5;  // drum centre, px
  double radiusPx = 176.0;        // inner radius, px (= drumRadiusM)
  double drumRadiusM = 0.027;
  double rim = 11.0, mount = 20.0;  // px: dark rim, then the mount ring
  double noise = 4.0, blur = 1.1;
  std::uint64_t seed = 1;
};

// Back light through the end plates: bright in the middle, falling off radially.
double backLight(double rho) { return 212.0 * (1.0 - 0.20 * rho * rho); }

cv::Mat render(const powdertwin::exchange::DumpSnapshot& snap, const Look& look, long index) {
  const double s = look.radiusPx / look.drumRadiusM;
  cv::Mat3f img(look.image, cv::Vec3f(0, 0, 0));
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double dx = x - look.cx, dy = y - look.cy;
      const double r = std::hypot(dx, dy);
      cv::Vec3f c;
      if (r <= look.radiusPx) {
        const float v = static_cast<float>(backLight(r / look.radiusPx));
        c = {v * 1.02f, v, v * 0.97f};
      } else if (r <= look.radiusPx + look.rim) {
        c = {58, 56, 54};
      } else if (r <= look.radiusPx + look.rim + look.mount) {
        const double a = std::atan2(dy, dx);
        const double bolt = std::fmod(a + 2 * std::numbers::pi, std::numbers::pi / 3.0) - std::numbers::pi / 6.0;
        const bool onBolt = std::fabs(bolt) * (look.radiusPx + look.rim + 0.5 * look.mount) < 4.0 &&
                            std::fabs(r - (look.radiusPx + look.rim + 0.5 * look.mount)) < 4.0;
        const float v = onBolt ? 60.0f : static_cast<float>(150.0 - 20.0 * (r - look.radiusPx - look.rim) / look.mount);
        c = {v, v, v};
      } else {
        const float v = static_cast<float>(34.0 + 10.0 * y / img.rows);
        c = {v, v * 0.98f, v * 0.95f};
      }
      img(y, x) = c;
    }
  // Spheres far to near (the camera looks along +y from y < 0), each a shaded disc clipped to the drum.
  std::vector<const powdertwin::exchange::DumpAtom*> order;
  order.reserve(snap.atoms.size());
  for (const auto& a : snap.atoms) order.push_back(&a);
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->y > b->y; });
  const cv::Vec3d light = cv::normalize(cv::Vec3d(-0.5, -0.6, 0.62));  // image x, image y, towards the camera
  const cv::Vec3d half = cv::normalize(light + cv::Vec3d(0, 0, 1));
  for (const auto* a : order) {
    const double px = look.cx + a->x * s, py = look.cy - a->z * s, pr = a->radius * s;
    const int x0 = std::max(0, static_cast<int>(std::floor(px - pr))), x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(px + pr)));
    const int y0 = std::max(0, static_cast<int>(std::floor(py - pr))), y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(py + pr)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double u = (x - px) / pr, v = (y - py) / pr;
        const double q = u * u + v * v;
        if (q >= 1.0 || std::hypot(x - look.cx, y - look.cy) > look.radiusPx) continue;
        const cv::Vec3d n(u, v, std::sqrt(1.0 - q));
        const double diffuse = std::max(0.0, n.dot(light));
        const double spec = std::pow(std::max(0.0, n.dot(half)), 24.0);
        const double level = 26.0 + 58.0 * diffuse + 70.0 * spec;
        img(y, x) = cv::Vec3f(static_cast<float>(level * 1.10), static_cast<float>(level * 1.0), static_cast<float>(level * 0.90));
      }
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), look.blur);
  std::mt19937_64 rng(look.seed * 1000003ULL + static_cast<std::uint64_t>(index));
  std::normal_distribution<float> noise(0.0f, static_cast<float>(look.noise));
  cv::Mat out(look.image, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3f c = img(y, x);
      for (int k = 0; k < 3; ++k) out.at<cv::Vec3b>(y, x)[k] = cv::saturate_cast<std::uint8_t>(c[k] + noise(rng));
    }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a LIGGGHTS/LAMMPS drum dump as lab footage (its own look, not the twin's camera)"};
  std::string dump, out;
  Look look;
  double fps = 25.0;
  app.add_option("--dump", dump, "dump (custom: id type x y z ... radius)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output .mp4")->required();
  app.add_option("--seed", look.seed, "noise seed");
  app.add_option("--fps", fps, "frames per second written into the file (the dump interval)");
  CLI11_PARSE(app, argc, argv);
  try {
    powdertwin::drum::VideoFileWriter writer(out, fps, look.image, true);
    long index = 0;
    powdertwin::exchange::readEngineDump(dump, [&](const powdertwin::exchange::DumpSnapshot& s) {
      writer.write(render(s, look, index++));
    });
    writer.finish();
    std::printf("%s: %ld frames %dx%d at %.1f fps, drum centre (%.1f, %.1f) px, inner radius %.0f px\n", out.c_str(), index,
                look.image.width, look.image.height, fps, look.cx, look.cy, look.radiusPx);
  } catch (const powdertwin::InputError& e) {
    std::cerr << "render_lab_footage: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "render_lab_footage: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
