// The firmware's settings by name, for the CONFIG command (docs/protocol.md): the one table of
// every fw::Config field a host may set, with its name, its range and how its value is written.
// The host formats the settings it pushes with the same table, so both sides print a value the
// same way and a read-back compares as text.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "reply_text.h"

namespace fw {

// How many settings there are; they are listed in this order.
size_t setting_count();

// "X.MAX_RATE" ... (upper case, as the listing prints it); nullptr past the end.
const char* setting_name(size_t index);

// "X.MAX_RATE=1150": setting `index` of `config` as the listing prints it.
void format_setting(const Config& config, size_t index, LineText& out);

// Why a CONFIG line was refused, and which of its words was at fault.
struct SettingsOutcome {
  enum class Kind : uint8_t {
    kApplied,
    kMalformed,  // a word without '=' (ERR 8)
    kUnknown,    // no such setting (ERR 16)
    kBadValue,   // not a value of the setting, or outside its range (ERR 17)
    kRepeated,   // the same setting twice in one line (ERR 6)
  } kind = Kind::kApplied;
  const char* name = nullptr;  // the offending word's name part, in the line
  size_t name_len = 0;
  size_t index = 0;  // the setting, for kBadValue
};

// Applies every `name=value` word of text[pos, len) to `config`, all or nothing: on any refusal
// `config` is left as it was.
SettingsOutcome apply_settings(const char* text, size_t len, size_t pos, Config& config);

// The range of setting `index` as "1..40000" (or its words, "LOOKAHEAD|STOP-AND-GO").
void format_range(size_t index, LineText& out);

}  // namespace fw
