#include "affine.h"

#include <cctype>
#include <cmath>
#include <vector>

#include "svg_numbers.h"

namespace svg {

namespace {
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) {
  return degrees * kPi / 180;
}
}  // namespace

Affine Affine::rotate_degrees(double degrees) {
  const double r = radians(degrees), cs = std::cos(r), sn = std::sin(r);
  return {cs, sn, -sn, cs, 0, 0};
}

Affine Affine::skew_x_degrees(double degrees) {
  return {1, 0, std::tan(radians(degrees)), 1, 0, 0};
}

Affine Affine::skew_y_degrees(double degrees) {
  return {1, std::tan(radians(degrees)), 0, 1, 0, 0};
}

double Affine::max_scale() const {
  // Singular values of [[a c] [b d]]: sqrt of the eigenvalues of M^T M.
  const double p = a * a + b * b, q = a * c + b * d, r = c * c + d * d;
  const double mean = (p + r) / 2, spread = std::sqrt((p - r) * (p - r) / 4 + q * q);
  return std::sqrt(mean + spread);
}

Affine operator*(const Affine& m, const Affine& n) {
  return {m.a * n.a + m.c * n.b, m.b * n.a + m.d * n.b,       m.a * n.c + m.c * n.d,
          m.b * n.c + m.d * n.d, m.a * n.e + m.c * n.f + m.e, m.b * n.e + m.d * n.f + m.f};
}

Affine parse_transform(const std::string& text) {
  Affine result;
  NumberScanner in(text);
  in.skip_separators();
  while (!in.done()) {
    std::string name;
    while (!in.done() && std::isalpha(static_cast<unsigned char>(in.peek()))) name += in.next();
    in.skip_space();
    if (name.empty() || in.done() || in.peek() != '(') {
      throw TransformError("expected a transform like translate(...) at '" + in.rest(12) + "'");
    }
    in.next();
    std::vector<double> args;
    in.skip_separators();
    while (!in.done() && in.peek() != ')') {
      double v;
      if (!in.number(v))
        throw TransformError("bad number in " + name + "(...) at '" + in.rest(12) + "'");
      args.push_back(v);
      in.skip_separators();
    }
    if (in.done()) throw TransformError(name + "( is never closed");
    in.next();
    const size_t n = args.size();
    auto need = [&](bool ok, const char* forms) {
      if (!ok) throw TransformError(name + " takes " + forms + ", not " + std::to_string(n));
    };
    Affine t;
    if (name == "matrix") {
      need(n == 6, "6 numbers");
      t = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (name == "translate") {
      need(n == 1 || n == 2, "1 or 2 numbers");
      t = Affine::translate(args[0], n == 2 ? args[1] : 0);
    } else if (name == "scale") {
      need(n == 1 || n == 2, "1 or 2 numbers");
      t = Affine::scale(args[0], n == 2 ? args[1] : args[0]);
    } else if (name == "rotate") {
      need(n == 1 || n == 3, "1 or 3 numbers");
      t = Affine::rotate_degrees(args[0]);
      if (n == 3)
        t = Affine::translate(args[1], args[2]) * t * Affine::translate(-args[1], -args[2]);
    } else if (name == "skewX") {
      need(n == 1, "1 number");
      t = Affine::skew_x_degrees(args[0]);
    } else if (name == "skewY") {
      need(n == 1, "1 number");
      t = Affine::skew_y_degrees(args[0]);
    } else {
      throw TransformError("unknown transform '" + name + "'");
    }
    result = result * t;
    in.skip_separators();
  }
  return result;
}

}  // namespace svg
