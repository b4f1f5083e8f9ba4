#include "image_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

namespace riprap::test {

namespace {

struct Rgb8 {
  int w = 0, h = 0, c = 0;
  std::vector<double> v;  // row-major, c channels
};

Rgb8 read(const std::filesystem::path& f) {
  Rgb8 img;
  if (!std::filesystem::exists(f)) return img;
  vtkNew<vtkPNGReader> r;
  r->SetFileName(f.c_str());
  r->Update();
  vtkImageData* d = r->GetOutput();
  int dims[3];
  d->GetDimensions(dims);
  img.w = dims[0];
  img.h = dims[1];
  img.c = std::min(d->GetNumberOfScalarComponents(), 3);
  img.v.resize(static_cast<std::size_t>(img.w * img.h * img.c));
  for (int y = 0; y < img.h; ++y) {
    for (int x = 0; x < img.w; ++x) {
      for (int k = 0; k < img.c; ++k) {
        img.v[static_cast<std::size_t>((y * img.w + x) * img.c + k)] =
            d->GetScalarComponentAsDouble(x, y, 0, k);
      }
    }
  }
  return img;
}

}  // namespace

std::string ImageDifference::describe() const {
  std::ostringstream s;
  if (!same_size) {
    s << "sizes differ (or an image is missing)";
  } else {
    s << width << "x" << height << ", 16x16 blocks: max mean-colour difference " << max_block
      << " (tolerance 6), mean " << mean_block << " (tolerance 0.5)";
  }
  return s.str();
}

ImageDifference compare_png(const std::filesystem::path& a, const std::filesystem::path& b) {
  const Rgb8 x = read(a), y = read(b);
  ImageDifference d;
  d.width = x.w;
  d.height = x.h;
  d.same_size = x.w > 0 && x.w == y.w && x.h == y.h && x.c == y.c;
  if (!d.same_size) return d;
  constexpr int kBlock = 16;
  int blocks = 0;
  for (int by = 0; by < x.h; by += kBlock) {
    for (int bx = 0; bx < x.w; bx += kBlock) {
      double worst = 0.0;
      for (int k = 0; k < x.c; ++k) {
        double sa = 0.0, sb = 0.0;
        int n = 0;
        for (int yy = by; yy < std::min(by + kBlock, x.h); ++yy) {
          for (int xx = bx; xx < std::min(bx + kBlock, x.w); ++xx) {
            const auto i = static_cast<std::size_t>((yy * x.w + xx) * x.c + k);
            sa += x.v[i];
            sb += y.v[i];
            ++n;
          }
        }
        worst = std::max(worst, std::abs(sa - sb) / n);
      }
      d.max_block = std::max(d.max_block, worst);
      d.mean_block += worst;
      ++blocks;
    }
  }
  d.mean_block /= std::max(blocks, 1);
  return d;
}

int distinct_block_colours(const std::filesystem::path& f) {
  const Rgb8 x = read(f);
  if (x.w <= 0) return 0;
  constexpr int kBlock = 16;
  std::set<std::array<long, 3>> colours;
  for (int by = 0; by < x.h; by += kBlock) {
    for (int bx = 0; bx < x.w; bx += kBlock) {
      std::array<long, 3> mean{0, 0, 0};
      for (int k = 0; k < x.c; ++k) {
        double sum = 0.0;
        int n = 0;
        for (int yy = by; yy < std::min(by + kBlock, x.h); ++yy) {
          for (int xx = bx; xx < std::min(bx + kBlock, x.w); ++xx) {
            sum += x.v[static_cast<std::size_t>((yy * x.w + xx) * x.c + k)];
            ++n;
          }
        }
        mean[static_cast<std::size_t>(k)] = std::lround(sum / n);
      }
      colours.insert(mean);
    }
  }
  return static_cast<int>(colours.size());
}

}  // namespace riprap::test
