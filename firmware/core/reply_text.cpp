#include "reply_text.h"

namespace fw {

LineText& LineText::add(char c) {
  if (len_ < kCapacity) {
    buf_[len_++] = c;
    buf_[len_] = '\0';
  }
  return *this;
}

LineText& LineText::add(const char* s) {
  while (*s) add(*s++);
  return *this;
}

LineText& LineText::add_uint(uint32_t v) {
  char digits[10];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) add(digits[--n]);
  return *this;
}

LineText& LineText::add_int(int32_t v) {
  if (v < 0) {
    add('-');
    // Negate in unsigned arithmetic so INT32_MIN does not overflow.
    return add_uint(0u - static_cast<uint32_t>(v));
  }
  return add_uint(static_cast<uint32_t>(v));
}

LineText& LineText::field(const char* key, int32_t v) {
  if (len_ > 0) add(' ');
  return add(key).add(':').add_int(v);
}

LineText& LineText::ufield(const char* key, uint32_t v) {
  if (len_ > 0) add(' ');
  return add(key).add(':').add_uint(v);
}

}  // namespace fw
