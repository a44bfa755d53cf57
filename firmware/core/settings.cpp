#include "settings.h"

namespace fw {

namespace {

enum class Field : uint8_t {
  kMaxPosition,
  kMaxRate,
  kAccel,
  kHomeRate,
  kHomeBackoff,
  kBacklash,
  kJerk,
  kPlanner,
  kJunction,
  kJunctionDeviation,
  kRestAtPaper,
  kCoilIdleOffMs,
};

enum class Format : uint8_t {
  kInteger,
  kThousandths,  // a decimal with up to 3 places, stored as a float (junction deviation, steps)
  kWord,         // one of `words`
};

struct Setting {
  const char* name;
  Field field;
  int8_t axis;  // -1 for a machine-wide setting
  Format format;
  int32_t lo, hi;  // for kThousandths in thousandths; for kWord the word's index
  const char* const* words;
};

const char* const kPlannerWords[] = {"STOP-AND-GO", "LOOKAHEAD", nullptr};    // PlannerMode order
const char* const kJunctionWords[] = {"DEVIATION", "JERK", "BOTH", nullptr};  // JunctionRule

// The ranges keep the step generator's integer arithmetic in 32 bits (the planner caps a block's
// rate at 40000 steps/s and its acceleration at 1e6 steps/s^2) and homing's seek limit in int32.
#define PENSCRIPT_AXIS_SETTINGS(A, I)                                                     \
  {A ".MAX_POSITION", Field::kMaxPosition, I, Format::kInteger, 1, 1000000000, nullptr},  \
      {A ".MAX_RATE", Field::kMaxRate, I, Format::kInteger, 1, 40000, nullptr},           \
      {A ".ACCEL", Field::kAccel, I, Format::kInteger, 1, 1000000, nullptr},              \
      {A ".HOME_RATE", Field::kHomeRate, I, Format::kInteger, 1, 40000, nullptr},         \
      {A ".HOME_BACKOFF", Field::kHomeBackoff, I, Format::kInteger, 0, 1000000, nullptr}, \
      {A ".BACKLASH", Field::kBacklash, I, Format::kInteger, 0, 100000, nullptr}, {       \
    A ".JERK", Field::kJerk, I, Format::kInteger, 0, 40000, nullptr                       \
  }

const Setting kSettings[] = {
    PENSCRIPT_AXIS_SETTINGS("X", kX),
    PENSCRIPT_AXIS_SETTINGS("Y", kY),
    PENSCRIPT_AXIS_SETTINGS("Z", kZ),
    {"PLANNER", Field::kPlanner, -1, Format::kWord, 0, 1, kPlannerWords},
    {"JUNCTION", Field::kJunction, -1, Format::kWord, 0, 2, kJunctionWords},
    {"JUNCTION_DEVIATION", Field::kJunctionDeviation, -1, Format::kThousandths, 0, 100000000,
     nullptr},
    {"REST_AT_PAPER", Field::kRestAtPaper, -1, Format::kInteger, 0, 1, nullptr},
    {"COIL_IDLE_OFF_MS", Field::kCoilIdleOffMs, -1, Format::kInteger, 0, 3600000, nullptr},
};
#undef PENSCRIPT_AXIS_SETTINGS

constexpr size_t kCount = sizeof(kSettings) / sizeof(kSettings[0]);

char upper(char c) {
  return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}
bool is_space(char c) {
  return c == ' ' || c == '\t';
}

bool same_word(const char* p, size_t n, const char* word) {
  size_t i = 0;
  for (; word[i] != '\0'; ++i) {
    if (i >= n || upper(p[i]) != word[i]) return false;
  }
  return i == n;
}

// The setting's value as an integer (thousandths for kThousandths, the word's index for kWord).
int32_t get(const Config& c, const Setting& s) {
  const AxisConfig* a = s.axis >= 0 ? &c.axis[s.axis] : nullptr;
  switch (s.field) {
    case Field::kMaxPosition:
      return a->max_position;
    case Field::kMaxRate:
      return static_cast<int32_t>(a->max_rate);
    case Field::kAccel:
      return static_cast<int32_t>(a->accel);
    case Field::kHomeRate:
      return static_cast<int32_t>(a->home_rate);
    case Field::kHomeBackoff:
      return a->home_backoff;
    case Field::kBacklash:
      return a->backlash;
    case Field::kJerk:
      return static_cast<int32_t>(a->jerk);
    case Field::kPlanner:
      return static_cast<int32_t>(c.planner);
    case Field::kJunction:
      return static_cast<int32_t>(c.junction);
    case Field::kJunctionDeviation:
      return static_cast<int32_t>(c.junction_deviation * 1000.0f + 0.5f);  // never negative
    case Field::kRestAtPaper:
      return c.rest_at_paper ? 1 : 0;
    case Field::kCoilIdleOffMs:
      return static_cast<int32_t>(c.coil_idle_off_ms);
  }
  return 0;
}

void set(Config& c, const Setting& s, int32_t v) {
  AxisConfig* a = s.axis >= 0 ? &c.axis[s.axis] : nullptr;
  const uint32_t u = static_cast<uint32_t>(v);  // every unsigned field's range starts at 0 or 1
  switch (s.field) {
    case Field::kMaxPosition:
      a->max_position = v;
      return;
    case Field::kMaxRate:
      a->max_rate = u;
      return;
    case Field::kAccel:
      a->accel = u;
      return;
    case Field::kHomeRate:
      a->home_rate = u;
      return;
    case Field::kHomeBackoff:
      a->home_backoff = v;
      return;
    case Field::kBacklash:
      a->backlash = v;
      return;
    case Field::kJerk:
      a->jerk = u;
      return;
    case Field::kPlanner:
      c.planner = static_cast<PlannerMode>(v);
      return;
    case Field::kJunction:
      c.junction = static_cast<JunctionRule>(v);
      return;
    case Field::kJunctionDeviation:
      c.junction_deviation = static_cast<float>(v) / 1000.0f;
      return;
    case Field::kRestAtPaper:
      c.rest_at_paper = v != 0;
      return;
    case Field::kCoilIdleOffMs:
      c.coil_idle_off_ms = u;
      return;
  }
}

void add_thousandths(LineText& out, int32_t v) {
  out.add_uint(static_cast<uint32_t>(v) / 1000u).add('.');
  const uint32_t frac = static_cast<uint32_t>(v) % 1000u;
  out.add(static_cast<char>('0' + frac / 100)).add(static_cast<char>('0' + frac / 10 % 10));
  out.add(static_cast<char>('0' + frac % 10));
}

// A decimal with an optional sign and, for kThousandths, up to three places ("3.4", "3.397").
// False when it is not one; a value too large for int32 comes back as a value outside every range.
bool parse_value(const Setting& s, const char* p, size_t n, int32_t& out) {
  if (s.format == Format::kWord) {
    for (int32_t i = 0; s.words[i] != nullptr; ++i) {
      if (same_word(p, n, s.words[i])) {
        out = i;
        return true;
      }
    }
    return false;
  }
  size_t i = 0;
  bool negative = false;
  if (i < n && (p[i] == '+' || p[i] == '-')) negative = p[i++] == '-';
  int64_t value = 0;
  int digits = 0, places = -1;  // places: digits after the point, -1 before one
  for (; i < n; ++i) {
    if (p[i] == '.' && s.format == Format::kThousandths && places < 0) {
      places = 0;
      continue;
    }
    if (p[i] < '0' || p[i] > '9') return false;
    if (places >= 3) return false;  // finer than the setting keeps
    if (value < (int64_t{1} << 40)) value = value * 10 + (p[i] - '0');
    ++digits;
    if (places >= 0) ++places;
  }
  if (digits == 0) return false;
  if (s.format == Format::kThousandths) {
    for (int k = places < 0 ? 0 : places; k < 3; ++k) value *= 10;
  }
  if (negative) value = -value;
  out = value > INT32_MAX ? INT32_MAX : value < INT32_MIN ? INT32_MIN : static_cast<int32_t>(value);
  return true;
}

}  // namespace

size_t setting_count() {
  return kCount;
}

const char* setting_name(size_t index) {
  return index < kCount ? kSettings[index].name : nullptr;
}

void format_setting(const Config& config, size_t index, LineText& out) {
  if (index >= kCount) return;
  const Setting& s = kSettings[index];
  const int32_t v = get(config, s);
  out.add(s.name).add('=');
  if (s.format == Format::kWord) {
    out.add(v >= s.lo && v <= s.hi ? s.words[v] : "?");
  } else if (s.format == Format::kThousandths) {
    add_thousandths(out, v);
  } else {
    out.add_int(v);
  }
}

void format_range(size_t index, LineText& out) {
  if (index >= kCount) return;
  const Setting& s = kSettings[index];
  if (s.format == Format::kWord) {
    for (int32_t i = 0; s.words[i] != nullptr; ++i) out.add(i > 0 ? "|" : "").add(s.words[i]);
  } else if (s.format == Format::kThousandths) {
    add_thousandths(out, s.lo);
    out.add("..");
    add_thousandths(out, s.hi);
  } else {
    out.add_int(s.lo).add("..").add_int(s.hi);
  }
}

SettingsOutcome apply_settings(const char* text, size_t len, size_t pos, Config& config) {
  Config changed = config;
  bool seen[kCount] = {};
  SettingsOutcome r;
  for (;;) {
    while (pos < len && is_space(text[pos])) ++pos;
    if (pos >= len) break;
    const char* word = text + pos;
    while (pos < len && !is_space(text[pos])) ++pos;
    const size_t n = static_cast<size_t>(text + pos - word);
    size_t eq = 0;
    while (eq < n && word[eq] != '=') ++eq;
    r.name = word;
    r.name_len = eq;
    if (eq == n || eq == 0) {
      r.kind = SettingsOutcome::Kind::kMalformed;
      return r;
    }
    size_t index = 0;
    while (index < kCount && !same_word(word, eq, kSettings[index].name)) ++index;
    if (index == kCount) {
      r.kind = SettingsOutcome::Kind::kUnknown;
      return r;
    }
    r.index = index;
    if (seen[index]) {
      r.kind = SettingsOutcome::Kind::kRepeated;
      return r;
    }
    seen[index] = true;
    const Setting& s = kSettings[index];
    int32_t value = 0;
    if (!parse_value(s, word + eq + 1, n - eq - 1, value) || value < s.lo || value > s.hi) {
      r.kind = SettingsOutcome::Kind::kBadValue;
      return r;
    }
    set(changed, s, value);
  }
  config = changed;
  r = SettingsOutcome{};
  return r;
}

}  // namespace fw
