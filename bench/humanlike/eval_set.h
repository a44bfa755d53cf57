// The evaluation sentences for legibility: ordinary English written for this benchmark, never
// trained on and never used to tune anything (issue 19, "Measured honestly"). The run checks that
// none of them is among the texts the networks could have learned from or been tuned on.
#pragma once
#include <string>
#include <vector>

namespace humanlike {

// One sentence a line; blank lines skipped. Throws std::runtime_error if the file cannot be read.
std::vector<std::string> read_sentences(const std::string& path);

// Lowercase letters and digits, every other run of characters one space: how texts are compared.
std::string normalised(const std::string& text);

// The sentences that occur in `texts`: the sentence inside a text, or a text of at least
// `min_chars` (normalised) inside the sentence, both normalised.
std::vector<std::string> seen_in(const std::vector<std::string>& sentences,
                                 const std::vector<std::string>& texts, size_t min_chars = 12);

}  // namespace humanlike
