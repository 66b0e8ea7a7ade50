// Real roots of quartics in single precision: the stabilised Ferrari-Lagrange method of
// Herbison-Evans (1995, "Solving quartics and cubics for graphics", Graphics Gems V), the one
// solver of those the thesis compared (3.3.3: Descartes, Neumark, Ferrari) that draws an exact
// torus on the GPU. Each step picks, among algebraically equal forms, the one without
// cancellation. Callers scale the unknown so the coefficients are of order one (no overflow
// guards here, unlike the double-precision original).

float quartic_cbrt(float x) { return sign(x) * pow(abs(x), 1.0 / 3.0); }

// One real root of y^3 + p y^2 + q y + r = 0, chosen as Herbison-Evans does for the resolvent:
// with three real roots the largest when p < 0, else the smallest.
float quartic_resolvent_root(float p, float q, float r) {
  float po3 = p / 3.0;
  float po3sq = po3 * po3;
  float v = r + po3 * (po3sq + po3sq - q);
  float uo3 = q / 3.0 - po3sq;
  float wsq = 4.0 * uo3 * uo3 * uo3 + v * v;
  if (wsq >= 0.0) {  // one real root (Cardano), the larger term first
    float mcube = 0.5 * (v <= 0.0 ? -v + sqrt(wsq) : -v - sqrt(wsq));
    float m = quartic_cbrt(mcube);
    return m + (m != 0.0 ? -uo3 / m : 0.0) - po3;
  }
  // Three real roots (wsq < 0 implies uo3 < 0): the trigonometric form.
  float s = sqrt(-uo3);
  float cosk = cos(acos(clamp(-v / (2.0 * s * -uo3), -1.0, 1.0)) / 3.0);
  if (po3 < 0.0) return 2.0 * s * cosk - po3;
  return s * (-cosk - sqrt(3.0 * max(1.0 - cosk * cosk, 0.0))) - po3;
}

// Roots of x^2 + b x + c = 0 into x; returns 2 or 0. The larger root first, the other from the
// product c, so neither suffers cancellation.
int quartic_quadratic(float b, float c, out vec2 x) {
  float dis = b * b - 4.0 * c;
  if (dis < 0.0) {
    x = vec2(0.0);
    return 0;
  }
  float q = 0.5 * (b > 0.0 ? -b - sqrt(dis) : -b + sqrt(dis));
  x = vec2(q, q == 0.0 ? -b : c / q);
  return 2;
}

// Real roots of x^4 + a x^3 + b x^2 + c x + d = 0 into x (unsorted, the rest unspecified);
// returns how many (0, 2 or 4). Factors the quartic into x^2 + gg x + hh and x^2 + g x + h.
int quartic_roots(float a, float b, float c, float d, out vec4 x) {
  x = vec4(0.0);
  float y = quartic_resolvent_root(b, a * c - 4.0 * d, (a * a - 4.0 * b) * d + c * c);
  float esq = 0.25 * a * a - b - y;
  float fsq = 0.25 * y * y - d;
  // Each is a difference of terms that may cancel to rounding noise: a pair of roots that is real
  // but whose factor is nearly a square would be lost to a tiny negative value.
  // 1e-5 lost whole curves of pixels on crambin's tori (every root gone); 1e-3 loses none there.
  if (esq < -1e-3 * (0.25 * a * a + abs(b) + abs(y)) || fsq < -1e-3 * (0.25 * y * y + abs(d))) return 0;
  esq = max(esq, 0.0);
  fsq = max(fsq, 0.0);
  float ef = -(0.25 * a * y + 0.5 * c);
  float e = sqrt(esq), f = sqrt(fsq);
  if (ef < 0.0) f = -f;
  // a y and c of one sign: ef has no cancellation, so derive the worse of e, f from it.
  if (sign(a) * sign(y) * sign(c) >= 0.0) {
    if (b < 0.0 && y < 0.0 && esq > 0.0) {
      f = ef / e;
    } else if (d < 0.0 && fsq > 0.0) {
      f = sqrt(fsq);
      e = ef / f;
    }
  }
  float g = 0.5 * a - e, gg = 0.5 * a + e;  // g gg = b + y
  if (b * y > 0.0 && e != 0.0) {
    if (a > 0.0) g = (b + y) / gg;
    else gg = (b + y) / g;
  }
  float h, hh;  // h hh = d
  if (y == 0.0 && f == 0.0) {
    h = 0.0;
    hh = 0.0;
  } else if (f * y < 0.0) {
    hh = -0.5 * y + f;
    h = d / hh;
  } else {
    h = -0.5 * y - f;
    hh = d / h;
  }
  vec2 x1, x2;
  int n1 = quartic_quadratic(gg, hh, x1);
  int n2 = quartic_quadratic(g, h, x2);
  if (n1 == 0) {
    x.xy = x2;
  } else {
    x = vec4(x1, x2);
  }
  return n1 + n2;
}
