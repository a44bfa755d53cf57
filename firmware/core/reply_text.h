// Builds one reply line in a fixed buffer: no heap, no printf (newlib's is large and not wanted
// in an interrupt-free main loop). Text that does not fit is cut off, never overrun.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fw {

class LineText {
 public:
  static constexpr size_t kCapacity = 128;

  LineText& add(const char* s);
  LineText& add(char c);
  LineText& add_uint(uint32_t v);
  LineText& add_int(int32_t v);
  // "KEY:<value>" with a leading space unless the line is empty.
  LineText& field(const char* key, int32_t v);
  LineText& ufield(const char* key, uint32_t v);

  const char* data() const { return buf_; }
  size_t size() const { return len_; }
  void clear() {
    len_ = 0;
    buf_[0] = '\0';
  }

 private:
  char buf_[kCapacity + 1] = {0};
  size_t len_ = 0;
};

}  // namespace fw
