// UNIPEN's labels are tokenised ("wasn ' t", "physics .", "( 709 )"); the ink has no such spaces.
// This undoes it, so the network learns that "physics." has no gap before the full stop.
#pragma once
#include <string>

namespace synth::corpus {

// Joins punctuation to the word it belongs to: no space before , . ; : ! ? ) ] } %, none after
// ( [ { $, contractions ("n ' t", "he ' s") closed up, and each pair of double quotes around its
// words. Text that is not tokenised comes back unchanged (runs of spaces become one).
std::string detokenize(const std::string& text);

}  // namespace synth::corpus
