#include "scene.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "errors.h"
#include "image_io.h"
#include "output_files.h"

namespace stereovp::golden {

namespace {

// splitmix64: fixed, portable sequence for a given seed (no dependence on library RNGs). Draw n
// after state s is mix(s + n * kGamma): any draw can be computed without the ones before it.
constexpr uint64_t kGamma = 0x9E3779B97F4A7C15ull;
uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
struct Rng {
  uint64_t s;
  uint64_t next() { return mix(s += kGamma); }
  int uniform(int lo, int hi) { return lo + int(next() % uint64_t(hi - lo + 1)); }  // inclusive
};

// Rich texture in the gray the matcher sees: fine per-pixel noise on a coarser blotch pattern
// and a per-layer base colour, integer arithmetic only. Texel (y, x) channel c takes the noise of
// draw (y * w + x) * 3 + c + 1 after s0, the order of a raster fill; texels are computed on
// demand (a scene reads about two per pixel, not one per layer), the generator left where the
// full fill would have left it.
struct Texture {
  static constexpr int kCell = 8;
  int w = 0, cw = 0;
  std::vector<int> coarse;
  int base[3] = {0, 0, 0};
  uint64_t s0 = 0;
  cv::Vec3b at(int y, int x) const {
    cv::Vec3b t;
    const uint64_t n = (uint64_t(y) * uint64_t(w) + uint64_t(x)) * 3;
    const size_t cell = (size_t(y) / kCell * size_t(cw) + size_t(x) / kCell) * 3;  // y, x >= 0
    uint64_t z = s0 + (n + 1) * kGamma;  // the state before channel c's draw is z + c * kGamma
    for (int c = 0; c < 3; ++c, z += kGamma) {
      const int noise = -45 + int(mix(z) % 91u);  // Rng::uniform(-45, 45)
      t[c] = uint8_t(std::clamp(base[c] + coarse[cell + size_t(c)] + noise, 0, 255));
    }
    return t;
  }
};

struct Layer {
  int disparity;
  bool disc;
  int x0, y0, x1, y1;  // rectangle (inclusive-exclusive) or the disc's bounding box
  int cx, cy, radius;
  Texture texture;  // (width + range) x height, indexed by surface x = left-image x
  bool covers(int x, int y) const {  // in left-image coordinates
    if (disc) {
      const int dx = x - cx, dy = y - cy;
      return dx * dx + dy * dy <= radius * radius;
    }
    return x >= x0 && x < x1 && y >= y0 && y < y1;
  }
};

Texture make_texture(Rng& rng, int w, int h) {
  Texture t;
  t.w = w;
  t.cw = w / Texture::kCell + 2;
  const int ch = h / Texture::kCell + 2;
  t.coarse.resize(size_t(t.cw) * size_t(ch) * 3);
  for (auto& c : t.coarse) c = rng.uniform(-60, 60);
  for (int& b : t.base) b = rng.uniform(60, 190);
  t.s0 = rng.s;
  rng.s += uint64_t(w) * uint64_t(h) * 3 * kGamma;  // past the w * h * 3 noise draws (mod 2^64)
  return t;
}

// The background plane first, the farthest surface, then objects at distinct disparities above
// it, sorted far to near; each layer's texture drawn after all shapes. Sets *objects.
std::vector<Layer> make_layers(Rng& rng, int W, int H, int D, int* objects) {
  std::vector<Layer> layers;
  Layer bg{};
  bg.disparity = std::max(1, D / 8);
  bg.x0 = 0, bg.y0 = 0, bg.x1 = W + D, bg.y1 = H;
  layers.push_back(bg);

  const int n_objects = std::clamp(std::min(W, H) / 80 + 3, 3, 8);
  std::vector<int> candidates;
  for (int d = bg.disparity + 2; d <= D - 2; ++d) candidates.push_back(d);
  for (size_t i = candidates.size(); i > 1; --i) std::swap(candidates[i - 1], candidates[rng.next() % i]);
  const int n = std::min<int>(n_objects, int(candidates.size()));
  std::vector<int> ds(candidates.begin(), candidates.begin() + n);
  std::sort(ds.begin(), ds.end());
  for (int i = 0; i < n; ++i) {
    Layer o{};
    o.disparity = ds[size_t(i)];
    o.disc = (rng.next() & 1) != 0;
    const int min_side = std::max(6, std::min(W, H) / 8), max_side = std::max(min_side + 1, std::min(W, H) / 3);
    if (o.disc) {
      o.radius = rng.uniform(min_side / 2, max_side / 2);
      o.cx = rng.uniform(o.radius, W - 1 - o.radius);
      o.cy = rng.uniform(o.radius, H - 1 - o.radius);
    } else {
      const int w = rng.uniform(min_side, max_side), h = rng.uniform(min_side, max_side);
      o.x0 = rng.uniform(0, W - w), o.y0 = rng.uniform(0, H - h);
      o.x1 = o.x0 + w, o.y1 = o.y0 + h;
    }
    layers.push_back(o);
  }
  for (auto& l : layers) l.texture = make_texture(rng, W + D, H);
  *objects = n;
  return layers;
}

// Visible layer of each pixel of row y: the nearest (highest) layer above the background that
// covers it -- in the right view, whose surface point is at x + d. Painting the layers far to
// near over the x range each can cover leaves that layer; covers() stays the only test.
void paint_row(const std::vector<Layer>& layers, int y, std::vector<uint8_t>& row, bool right_view) {
  const int W = int(row.size());
  std::fill(row.begin(), row.end(), uint8_t(0));
  for (size_t k = 1; k < layers.size(); ++k) {
    const Layer& l = layers[k];
    const int ly0 = l.disc ? l.cy - l.radius : l.y0, ly1 = l.disc ? l.cy + l.radius + 1 : l.y1;
    if (y < ly0 || y >= ly1) continue;
    const int shift = right_view ? l.disparity : 0;  // row x sees surface x + shift
    const int lx0 = l.disc ? l.cx - l.radius : l.x0, lx1 = l.disc ? l.cx + l.radius + 1 : l.x1;
    for (int x = std::max(0, lx0 - shift); x < std::min(W, lx1 - shift); ++x)
      if (l.covers(x + shift, y)) row[size_t(x)] = uint8_t(k);
  }
}

// Both views, the ground truth and the non-occluded mask of the scene (s.left ... s.nonocc
// allocated), and the visible layer of every left pixel.
cv::Mat render_views(const std::vector<Layer>& layers, Scene& s) {
  const int W = s.left.cols, H = s.left.rows;
  std::vector<uint8_t> left_k(static_cast<size_t>(W)), right_k(static_cast<size_t>(W));
  cv::Mat layer_map(H, W, CV_8UC1);
  for (int y = 0; y < H; ++y) {
    paint_row(layers, y, left_k, false);
    paint_row(layers, y, right_k, true);
    cv::Vec3b* left = s.left.ptr<cv::Vec3b>(y);
    cv::Vec3b* right = s.right.ptr<cv::Vec3b>(y);
    uint8_t* gt = s.gt.ptr<uint8_t>(y);
    uint8_t* nonocc = s.nonocc.ptr<uint8_t>(y);
    uint8_t* map = layer_map.ptr<uint8_t>(y);
    for (int x = 0; x < W; ++x) {
      const int k = left_k[size_t(x)];
      const Layer& l = layers[size_t(k)];
      left[x] = l.texture.at(y, x);
      map[x] = uint8_t(k);
      const int xr = x - l.disparity;
      if (xr >= 0 && right_k[size_t(xr)] == k) {
        gt[x] = uint8_t(l.disparity * s.gt_scale);
        nonocc[x] = 255;
        s.max_disparity = std::max(s.max_disparity, l.disparity);
      }
    }
    // A right pixel shows surface point xs = x + d of its layer: where the left view shows the
    // same layer there, the texel is already in the left row.
    for (int x = 0; x < W; ++x) {
      const int kr = right_k[size_t(x)];
      const Layer& lr = layers[size_t(kr)];
      const int xs = x + lr.disparity;
      right[x] = xs < W && left_k[size_t(xs)] == kr ? left[xs] : lr.texture.at(y, xs);
    }
  }
  return layer_map;
}

// Discontinuity band: the non-occluded pixels within 4 px (Chebyshev) of a change of visible surface.
cv::Mat discontinuity_mask(const cv::Mat& layer_map, const cv::Mat& nonocc) {
  const int W = layer_map.cols, H = layer_map.rows;
  cv::Mat edge = cv::Mat::zeros(H, W, CV_8UC1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t k = layer_map.at<uint8_t>(y, x);
      if ((x + 1 < W && layer_map.at<uint8_t>(y, x + 1) != k) || (y + 1 < H && layer_map.at<uint8_t>(y + 1, x) != k))
        edge.at<uint8_t>(y, x) = 1;
    }
  cv::Mat disc = cv::Mat::zeros(H, W, CV_8UC1);
  const int band = 4;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!edge.at<uint8_t>(y, x)) continue;
      for (int v = std::max(0, y - band); v <= std::min(H - 1, y + band + 1); ++v)
        for (int u = std::max(0, x - band); u <= std::min(W - 1, x + band + 1); ++u)
          if (nonocc.at<uint8_t>(v, u)) disc.at<uint8_t>(v, u) = 255;
    }
  return disc;
}

}  // namespace

Scene make_scene(const SceneParams& params) {
  if (params.width < 16 || params.height < 16 || params.width > 8192 || params.height > 8192)
    throw InputError("scene size " + std::to_string(params.width) + "x" + std::to_string(params.height) +
                     " is outside 16x16 .. 8192x8192");
  if (params.range < 2 || params.range > 128)
    throw InputError("scene disparity range " + std::to_string(params.range) + " is outside 2..128");
  const int W = params.width, H = params.height, D = params.range;
  Rng rng{params.seed * 0x2545F4914F6CDD1Dull + 1};
  Scene s;
  s.params = params;
  const std::vector<Layer> layers = make_layers(rng, W, H, D, &s.objects);
  s.gt_scale = std::max(1, 255 / (D - 1));
  s.left.create(H, W, CV_8UC3);
  s.right.create(H, W, CV_8UC3);
  s.gt = cv::Mat::zeros(H, W, CV_8UC1);
  s.nonocc = cv::Mat::zeros(H, W, CV_8UC1);
  const cv::Mat layer_map = render_views(layers, s);
  s.disc = discontinuity_mask(layer_map, s.nonocc);
  return s;
}

void write_scene(const Scene& scene, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError("cannot create output directory '" + dir + "'");
  const fs::path d(dir);
  write_image((d / "left.png").string(), scene.left);
  write_image((d / "right.png").string(), scene.right);
  write_image((d / "gt.png").string(), scene.gt);
  write_image((d / "nonocc.png").string(), scene.nonocc);
  write_image((d / "disc.png").string(), scene.disc);
  std::ostringstream meta;
  meta << "width=" << scene.params.width << "\nheight=" << scene.params.height << "\ngt_scale=" << scene.gt_scale
       << "\ngt_max_disparity=" << scene.max_disparity << "\nrecommended_disparity_range=" << scene.params.range
       << "\nmasks=generated (nonocc, disc)\nseed=" << scene.params.seed << "\nobjects=" << scene.objects
       << "\nsource=stereovp built-in synthetic scene\n";
  write_text_file(d / "meta.txt", meta.str());
}

}  // namespace stereovp::golden
