#include "svg_path.h"

#include <cctype>
#include <cstring>

#include "svg_numbers.h"

namespace svg {

namespace {

int arguments_of(char upper) {
  switch (upper) {
    case 'M':
    case 'L':
    case 'T':
      return 2;
    case 'H':
    case 'V':
      return 1;
    case 'C':
      return 6;
    case 'S':
    case 'Q':
      return 4;
    case 'A':
      return 7;
    case 'Z':
      return 0;
    default:
      return -1;
  }
}

}  // namespace

void parse_path_data(const std::string& d, PathSink& out) {
  NumberScanner in(d);
  auto fail = [&](const std::string& what) {
    throw PathDataError("path data at character " + std::to_string(in.position() + 1) + " ('" +
                        in.rest(10) + "'): " + what);
  };
  char command = 0;
  Vec2 cur, start, last_control;
  char last_upper = 0;  // the previous command, for the reflections of S and T
  in.skip_space();
  if (in.done()) return;  // an empty d draws nothing (and is not an error in SVG)
  while (true) {
    in.skip_space();
    if (in.done()) break;
    const char c = in.peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      if (arguments_of(static_cast<char>(std::toupper(c))) < 0)
        fail(std::string("unknown command '") + c + "'");
      command = in.next();
    } else if (command == 0) {
      fail("path data must start with M or m");
    } else if (command == 'Z' || command == 'z') {
      fail("a number after Z");
    } else if (command == 'M') {
      command = 'L';  // coordinates after a moveto are linetos
    } else if (command == 'm') {
      command = 'l';
    }
    if (command != 'M' && command != 'm' && last_upper == 0)
      fail("path data must start with M or m");
    const bool rel = std::islower(static_cast<unsigned char>(command));
    const char upper = static_cast<char>(std::toupper(command));
    double a[7];
    const int n = arguments_of(upper);
    for (int k = 0; k < n; ++k) {
      in.skip_separators();
      bool ok;
      if (upper == 'A' && (k == 3 || k == 4)) {
        bool f = false;  // read below even when flag() fails
        ok = in.flag(f);
        a[k] = f;
      } else {
        ok = in.number(a[k]);
      }
      if (!ok)
        fail(std::string("expected ") +
             (upper == 'A' && (k == 3 || k == 4) ? "a flag (0 or 1)" : "a number") + " for " +
             command);
    }
    // A coordinate as written when absolute (not 0 + it, which would turn -0 into +0).
    auto ax = [&](double v) { return rel ? cur.x + v : v; };
    auto ay = [&](double v) { return rel ? cur.y + v : v; };
    Vec2 control = cur;  // the reflected control point for S and T
    switch (upper) {
      case 'M':
        cur = start = {ax(a[0]), ay(a[1])};
        out.move_to(cur);
        break;
      case 'L':
        cur = {ax(a[0]), ay(a[1])};
        out.line_to(cur);
        break;
      case 'H':
        cur.x = ax(a[0]);
        out.line_to(cur);
        break;
      case 'V':
        cur.y = ay(a[0]);
        out.line_to(cur);
        break;
      case 'C': {
        const Vec2 c1{ax(a[0]), ay(a[1])}, c2{ax(a[2]), ay(a[3])}, e{ax(a[4]), ay(a[5])};
        out.cubic_to(c1, c2, e);
        last_control = c2;
        cur = e;
        break;
      }
      case 'S': {
        if (last_upper == 'C' || last_upper == 'S')
          control = {2 * cur.x - last_control.x, 2 * cur.y - last_control.y};
        const Vec2 c2{ax(a[0]), ay(a[1])}, e{ax(a[2]), ay(a[3])};
        out.cubic_to(control, c2, e);
        last_control = c2;
        cur = e;
        break;
      }
      case 'Q': {
        const Vec2 c1{ax(a[0]), ay(a[1])}, e{ax(a[2]), ay(a[3])};
        out.quad_to(c1, e);
        last_control = c1;
        cur = e;
        break;
      }
      case 'T': {
        if (last_upper == 'Q' || last_upper == 'T')
          control = {2 * cur.x - last_control.x, 2 * cur.y - last_control.y};
        const Vec2 e{ax(a[0]), ay(a[1])};
        out.quad_to(control, e);
        last_control = control;
        cur = e;
        break;
      }
      case 'A': {
        const Vec2 e{ax(a[5]), ay(a[6])};
        out.arc_to(a[0], a[1], a[2], a[3] != 0, a[4] != 0, e);
        cur = e;
        break;
      }
      case 'Z':
        out.close();
        cur = start;
        break;
    }
    last_upper = upper;
    in.skip_separators();
  }
}

}  // namespace svg
