// The profile's firmware settings, given to the machine at every connect (as Klipper configures
// its MCU at start): CONFIG sets them, a CONFIG listing reads them back, and anything but an exact
// match stops before a byte of the job is sent (docs/protocol.md, docs/machine-profile.md).
#pragma once
#include <string>
#include <vector>

#include "link/streamer.h"
#include "machine/profile.h"

namespace penscript::link {

// The profile's settings as the firmware lists them, "X.MAX_RATE=1150", in the firmware's order
// (firmware/core/settings.h formats both sides, so they compare as text).
std::vector<std::string> firmware_settings(const machine::Profile& profile);

// Where the profile sets a firmware setting: "axes.x.max_rate" for "X.MAX_RATE".
std::string profile_key_of(const std::string& setting);

// Sets every firmware setting of the profile on a connected machine (those it does not already
// hold, as a first listing shows), reads them back, and reads LIMITS again if the travel changed.
// The settings go out on numbered lines, so a damaged one is refused by its checksum and never
// half applied; replies carry no checksum, so a setting counts only once a CONFIG listing shows
// exactly its value, and what is not confirmed is pushed again. Throws LinkError saying which
// setting and what to do when the firmware refuses one, lacks one or CONFIG itself (an older
// firmware), or keeps another value. Call it after Streamer::connect() and before the first job.
void configure_machine(Streamer& streamer, const machine::Profile& profile);

}  // namespace penscript::link
