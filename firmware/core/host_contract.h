// What the host shares with the firmware, in one header: the host (src/machine, src/link) includes
// this and nothing else of firmware/core, so the contract between the two ends is this list.
// Each part is the firmware's own code, so both ends agree by construction:
//  - config.h: the machine's limits in steps (fw::Config), which the host derives from its profile;
//  - settings.h: the CONFIG setting names and how a value is written, for the settings the host
//    pushes and reads back;
//  - protocol.h: the ERR and ALARM codes and their texts;
//  - crc32.h: the CRC-32 that ends every numbered line.
// The wire format itself is docs/protocol.md.
#pragma once

#include "config.h"
#include "crc32.h"
#include "protocol.h"
#include "settings.h"
