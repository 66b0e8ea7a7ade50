#pragma once
// Independent assertions on rendered images, one set per golden session: a golden reference is
// written by the code, so each is paired with facts about the picture that come from elsewhere —
// the data README (7 Na+ ions in TEM-1, T-joints in the wingbox), the documented overlay colours
// (boundary edges orange 255,140,0; T-joints magenta 220,0,220; warp diagonals yellow 255,220,0
// or red beyond the hard limit), CPK colour conventions (O red, N blue, S yellow) and the viridis
// ramp (purple low, green-yellow high; no red in it).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "tessera/core/image.hpp"

namespace tessera::test {

using PixelTest = std::function<bool(int r, int g, int b)>;

inline bool is_background(int r, int g, int b) { return r > 245 && g > 245 && b > 245; }  // white
inline bool is_red(int r, int g, int b) { return r > 150 && g < 80 && b < 80; }
inline bool is_blue(int r, int g, int b) { return b > 120 && r < 100 && g < 130; }
inline bool is_yellow(int r, int g, int b) { return r > 200 && g > 180 && b < 60; }
inline bool is_orange(int r, int g, int b) { return r > 220 && g > 100 && g < 170 && b < 40; }
inline bool is_magenta(int r, int g, int b) { return r > 180 && g < 40 && b > 180; }
inline bool is_dark(int r, int g, int b) { return r < 60 && g < 60 && b < 60; }
inline bool is_violet(int r, int g, int b) { return b > g + 20 && r > g + 20; }  // viridis' low end, lit
inline bool is_bluish(int r, int g, int b) { return b > r + 30; }               // viridis below its middle
inline bool is_green(int r, int g, int b) { return g > b + 40 && g > 100; }      // viridis' high end
inline bool is_warp_yellow(int r, int g, int b) { return r > 245 && g > 205 && g < 235 && b < 15; }  // 255,220,0 unlit

inline std::size_t count(const Image& img, const PixelTest& t) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) n += t(img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]);
  return n;
}

inline std::size_t foreground(const Image& img) {
  return count(img, [](int r, int g, int b) { return !is_background(r, g, b); });
}

/// Pixels per hue bin (12 bins of 30 deg) among saturated pixels (max - min channel > 60).
inline std::array<std::size_t, 12> hue_bins(const Image& img) {
  std::array<std::size_t, 12> bins{};
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
    if (mx - mn <= 60) continue;
    double h = mx == r ? double(g - b) / (mx - mn) : mx == g ? 2.0 + double(b - r) / (mx - mn) : 4.0 + double(r - g) / (mx - mn);
    h = h < 0 ? h + 6 : h;
    ++bins[std::size_t(h * 2) % 12];
  }
  return bins;
}

inline int hues_with_at_least(const Image& img, std::size_t pixels) {
  int n = 0;
  for (auto c : hue_bins(img)) n += c >= pixels;
  return n;
}

/// Connected (4-neighbour) foreground regions of at least `min_pixels`.
inline int foreground_regions(const Image& img, std::size_t min_pixels) {
  const int w = img.width, h = img.height;
  std::vector<int> label(std::size_t(w) * h, 0);
  int regions = 0, next = 0;
  std::vector<int> stack;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = std::size_t(y) * w + x;
      const auto* p = img.pixel(x, y);
      if (label[k] || is_background(p[0], p[1], p[2])) continue;
      label[k] = ++next;
      std::size_t size = 0;
      stack.assign(1, int(k));
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        ++size;
        const int cx = c % w, cy = c / w;
        const int nb[4][2] = {{cx - 1, cy}, {cx + 1, cy}, {cx, cy - 1}, {cx, cy + 1}};
        for (const auto& q : nb) {
          if (q[0] < 0 || q[1] < 0 || q[0] >= w || q[1] >= h) continue;
          const std::size_t j = std::size_t(q[1]) * w + q[0];
          const auto* s = img.pixel(q[0], q[1]);
          if (label[j] || is_background(s[0], s[1], s[2])) continue;
          label[j] = next;
          stack.push_back(int(j));
        }
      }
      regions += size >= min_pixels;
    }
  return regions;
}

/// Pixels one pixel wide that are lighter or darker than both neighbours across them (by over 40
/// grey levels): the cracks a ray-cast surface shows where a patch loses its hit. A lit smooth
/// surface has next to none; silhouettes are steps, not ridges.
inline int one_pixel_ridges(const Image& img) {
  auto lum = [&](int x, int y) { const auto* p = img.pixel(x, y); return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000; };
  int n = 0;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      const int c = lum(x, y);
      const int d[4] = {c - lum(x - 1, y), c - lum(x + 1, y), c - lum(x, y - 1), c - lum(x, y + 1)};
      auto ridge = [](int a, int b) { return std::abs(a) > 40 && std::abs(b) > 40 && (a > 0) == (b > 0); };
      n += ridge(d[0], d[1]) || ridge(d[2], d[3]);
    }
  return n;
}

/// The independent assertions for one golden session (every session in golden_test.cpp has some).
inline void expect_content(const std::string& session, const Image& img) {
  SCOPED_TRACE("content of " + session);
  const double fg = double(foreground(img)) / double(img.width * img.height);
  auto n = [&](const PixelTest& t) { return count(img, t); };
  if (session == "shark_edges") {  // one uniform mesh with dark element edges, no overlays
    EXPECT_GT(fg, 0.1);
    EXPECT_GT(n(is_dark), 100u);
    EXPECT_EQ(n(is_red) + n(is_orange) + n(is_magenta), 0u);
  } else if (session == "crn_spacefill" || session == "crn_ball_and_stick") {  // CPK: O red, N blue
    EXPECT_GT(n(is_red), 50u);
    EXPECT_GT(n(is_blue), 50u);
    // Spheres of van der Waals radius cover more than balls and sticks.
    if (session == "crn_spacefill") {
      EXPECT_GT(fg, 0.09);
    } else {
      EXPECT_LT(fg, 0.08);
    }
  } else if (session == "sphere_in_mesh") {  // a sulfur (CPK yellow) sphere on a uniform plane
    EXPECT_GT(n(is_yellow), 500u);
    EXPECT_GT(fg, 0.5);
  } else if (session == "w1000_parts") {  // parts in distinct categorical colours
    EXPECT_GE(hues_with_at_least(img, 100), 3);
    EXPECT_EQ(n(is_red), 0u);
  } else if (session == "w1000_warping") {
    // No W1000 quad warps beyond the 45 deg hard limit (max 38.06 deg, docs/quality.md): no red
    // element and no red diagonal; quads beyond the 15 deg target carry yellow diagonals, and
    // their colours run down the ramp towards blue and violet.
    EXPECT_EQ(n(is_red), 0u);
    EXPECT_GT(n(is_warp_yellow), 100u);
    EXPECT_GT(n(is_bluish), 1000u);
  } else if (session == "w1000_min_angle") {
    // Min angle on viridis 30 .. 90 deg: W1000 is mostly near-square quads (5,641 CQUAD4, README),
    // so mostly the yellow end, some bluish lower half, and no red: no shell's smallest angle is
    // below the 10 deg hard limit (RelaxGolden counts them from the corners).
    EXPECT_EQ(n(is_red), 0u);
    EXPECT_GT(n(is_bluish), 500u);
    EXPECT_GT(double(n([](int r, int g, int b) { return r > 150 && g > 150 && b < 100; })), 0.5 * fg * img.width * img.height);
  } else if (session == "wingbox_topology") {  // 6 boundary loops (orange), 256 T-joint edges (magenta)
    EXPECT_GT(n(is_orange), 500u);
    EXPECT_GT(n(is_magenta), 100u);
  } else if (session == "aon_chains") {  // 21 chains by chain colour
    EXPECT_GE(hues_with_at_least(img, 100), 5);
  } else if (session == "tem1_no_water") {
    // Water hidden: the protein and TEM-1's 7 Na+ ions (README) are all that is drawn, each ion
    // a separate sphere beside the protein.
    EXPECT_EQ(foreground_regions(img, 20), 8);
  } else if (session == "tem1_water_lines") {
    // 8,512 waters as lines, each bond half red (oxygen) and half hydrogen. White hydrogens keep a
    // 3:1 contrast against the white background: a flat mid grey (about 149) instead of vanishing
    // (167 such pixels before that, 11,678 after). Together they are nearly all that is drawn.
    const double area = fg * img.width * img.height;
    const auto grey = n([](int r, int g, int b) { return std::abs(r - g) <= 1 && std::abs(g - b) <= 1 && r >= 140 && r <= 158; });
    EXPECT_GT(double(n(is_red)), 0.3 * area);
    EXPECT_GT(double(grey), 0.3 * area);
    EXPECT_GT(double(n(is_red) + grey), 0.8 * area);
  } else if (session == "dti_small64d_direction") {
    // |e1| as RGB: small_64D's bundles run along x (red) and y (green), some along z (blue); the
    // grey FA slice shows between them.
    EXPECT_GT(n(is_red), 500u);
    EXPECT_GT(n(is_green), 500u);
    EXPECT_GT(n([](int r, int g, int b) { return std::abs(r - g) < 12 && std::abs(g - b) < 12 && r > 60 && r < 235; }), 200u);
    EXPECT_GT(fg, 0.1);
  } else if (session == "dti_small64d_westin") {
    // Westin on moderate anisotropy (median FA 0.35): red (isotropic) and green-yellow mixtures,
    // never blue.
    EXPECT_GT(n([](int r, int g, int b) { return r > 120 && b < 60 && g > 60; }), 500u);
    EXPECT_LT(n([](int r, int g, int b) { return b > r + 40 && b > g + 40; }), 20u);
    EXPECT_GT(fg, 0.1);
  } else if (session == "tem1_solvent_filter") {
    // The first hydration shell only: waters within 3 Å hug the grey protein lines, coloured by
    // distance on blue-white-red, so both ends show; the bulk water (8,500 molecules) is gone,
    // which leaves more than half of the picture background.
    EXPECT_GT(n([](int r, int g, int b) { return b > r + 60 && b > g + 20; }), 300u);
    EXPECT_GT(n([](int r, int g, int b) { return r > b + 60 && r > g + 40; }), 300u);
    EXPECT_LT(fg, 0.5);
    EXPECT_GT(fg, 0.1);
  } else if (session == "tem1_rmsf") {
    // RMSF on viridis: mostly the violet low end, the mobile loops at the green-yellow end, and no
    // red (the ramp has none, CPK oxygens would).
    EXPECT_EQ(n(is_red), 0u);
    EXPECT_GT(double(n(is_violet)), 0.3 * fg * img.width * img.height);
    EXPECT_GT(n(is_green), 5u);
  } else if (session == "w1000_holes") {
    // A grey surface: the only saturated red is the holes' loops (230, 30, 30), the only yellow
    // the open chains (240, 200, 0), both drawn 4 px wide over the surface.
    const auto hole_red = n([](int r, int g, int b) { return r > 180 && g < 90 && b < 90; });
    const auto chain_yellow = n([](int r, int g, int b) { return r > 180 && g > 150 && b < 80; });
    EXPECT_GT(hole_red, 300u);
    EXPECT_GT(chain_yellow, 300u);
  } else if (session == "fold_hole_fill") {
    // Two parts in two categorical colours (the folded plate, the patch), the fold drawn as a
    // feature line across the whole plate: through the patch as well as the plate around it.
    EXPECT_GE(hues_with_at_least(img, 300), 2);
    EXPECT_GT(fg, 0.1);
    // The crease in feature green (0, 200, 60), 3 px wide over the plate's full height (about
    // 230 px here): a line stopping at the patch would have some 90 px less.
    EXPECT_GT(n([](int r, int g, int b) { return g > 150 && r < 80 && b < 120; }), 500u);
  } else if (session == "shark_min_angle" || session == "shark_remeshed_min_angle") {
    // Min angle on viridis 10 .. 90 deg. The shark as meshed is slender triangles (3,233 elements
    // past a hard limit, `tessera fe check`): the dark, purple end, no yellow. Remeshed it is
    // near-square quads: the yellow end, hardly any purple (docs/remesh.md).
    EXPECT_GT(fg, 0.1);
    const double area = fg * img.width * img.height;
    const double yellow = double(n([](int r, int g, int b) { return r > 150 && g > 150 && b < 100; })) / area;
    const double purple = double(n([](int r, int g, int b) { return r < 110 && g < 80 && b > 50; })) / area;
    if (session == "shark_min_angle") {
      EXPECT_LT(yellow, 0.01);
      EXPECT_GT(purple, 0.12);
    } else {
      EXPECT_GT(yellow, 0.12);
      EXPECT_LT(purple, 0.03);
    }
  } else if (session == "crn_cartoon_ss" || session == "tem1_cartoon_frame100") {
    // By secondary structure: helices red (220, 40, 40), strands blue (40, 90, 230); 1CRN has two
    // helices and a two-stranded sheet (HELIX/SHEET records), TEM-1 a class A beta-lactamase's
    // helices and five-stranded sheet. A cartoon covers far less than spacefill (crn_spacefill > 9 %).
    EXPECT_GT(n(is_red), 300u);
    EXPECT_GT(n(is_blue), 100u);
    EXPECT_LT(fg, 0.4);
    if (session == "tem1_cartoon_frame100") {
      EXPECT_EQ(foreground_regions(img, 200), 1) << "one chain, no water, no ions";
    }
  } else if (session == "aon_cartoon_chain") {  // 21 chains by chain colour, as aon_chains
    EXPECT_GE(hues_with_at_least(img, 100), 5);
  } else if (session == "crn_ses_closeup") {
    // A close-up of crambin's SES filling the view, CPK colours blended across tori and concave
    // triangles: no background, O red and C grey both large, and no pixel-wide cracks (the torus
    // pass once lost its roots along curves: 24 such pixels; a clean surface has 4).
    EXPECT_GT(fg, 0.9);
    EXPECT_GT(double(n(is_red)), 0.1 * img.width * img.height);
    EXPECT_GT(double(n([](int r, int g, int b) { return std::abs(r - g) < 12 && std::abs(g - b) < 12 && r > 60 && r < 200; })),
              0.2 * img.width * img.height);
    EXPECT_LE(one_pixel_ridges(img), 8);
  } else if (session == "ses_spindle") {
    // Two carbons 5.6 Å apart, probe 1.4 Å: a spindle torus. Its spindle is cut away, so the SES is
    // two spheres, each with a cusp pointing at the other, not joined (two regions), coloured by
    // index (first blue, last red).
    EXPECT_EQ(foreground_regions(img, 100), 2);
    EXPECT_GT(n(is_red), 2000u);
    EXPECT_GT(n(is_blue), 2000u);
  } else if (session == "aon_ses_chain") {  // 21 chains by chain colour, as aon_chains
    EXPECT_GE(hues_with_at_least(img, 100), 5);
    EXPECT_EQ(foreground_regions(img, 200), 1);
  } else if (session == "tem1_ses_frame100") {
    // TEM-1's protein SES on trajectory frame 100 by residue type: one closed surface (no water,
    // no ions), the four residue-type colours.
    EXPECT_EQ(foreground_regions(img, 200), 1);
    EXPECT_GE(hues_with_at_least(img, 200), 3);
    EXPECT_GT(fg, 0.08);
  } else if (session == "crn_haptics_contact") {
    // The stylus pressed 0.7 Å into crambin's grey SES is drawn where the surface holds it: an
    // orange sphere outside the surface, the crimson contact point between the two, touching both.
    EXPECT_GT(n(is_orange), 400u);
    const std::size_t crimson = n(is_red);
    EXPECT_GT(crimson, 15u);
    EXPECT_LT(crimson, n(is_orange));
    // Orange by hue, shaded or lit (the stylus's rim is darker than is_orange allows).
    auto stylus = [](int r, int g, int b) { return r > 120 && g > 0.4 * r && g < 0.75 * r && b < 30; };
    int touching = 0;  // crimson pixels with a stylus one within 2 px
    for (int y = 2; y + 2 < img.height; ++y)
      for (int x = 2; x + 2 < img.width; ++x) {
        const auto* p = img.pixel(x, y);
        if (!is_red(p[0], p[1], p[2])) continue;
        bool near = false;
        for (int dy = -2; dy <= 2 && !near; ++dy)
          for (int dx = -2; dx <= 2 && !near; ++dx) {
            const auto* q = img.pixel(x + dx, y + dy);
            near = stylus(q[0], q[1], q[2]);
          }
        touching += near;
      }
    EXPECT_GT(touching, 5);
    EXPECT_GT(fg, 0.4);
  } else if (session == "tem1_pathlines_direct" || session == "tem1_pathlines_clustered") {
    // Over a grey cartoon (no hue of its own), docs/pathlines.md's colour maps: in direct mode the
    // time map's four stops, red (hue bin 0-30 deg), yellow (30-90), cyan (180-210) and blue
    // (210-270), and little green (only where the map passes between yellow and cyan); clustered,
    // the slow clusters' green (40, 170, 70: hue 138 deg) and the edges' yellow-to-blue.
    const auto bins = hue_bins(img);
    const std::size_t red = bins[0] + bins[11], yellow = bins[1] + bins[2], green = bins[4], cyan = bins[6], blue = bins[7] + bins[8];
    EXPECT_GT(yellow, 1000u);
    EXPECT_GT(blue, 1000u);
    if (session == "tem1_pathlines_direct") {
      EXPECT_GT(red, 1000u);
      EXPECT_GT(cyan, 1000u);
      EXPECT_LT(green, 600u);
    } else {
      EXPECT_GT(green, 2000u);
    }
  } else {
    ADD_FAILURE() << "golden session " << session << " has no independent assertion";
  }
}

}  // namespace tessera::test
