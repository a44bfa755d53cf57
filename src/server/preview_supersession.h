// Previews supersede each other. The Write page asks for a preview at each pause in typing; with
// the network a long text is seconds of sampling, and the answer the person waits for is always
// the newest one. So each page numbers its previews (the request's preview_page and preview_seq,
// as web/app.js's previewSeq), and a preview that starts cancels the page's older one still being
// written (synth/cancel.h), which then answers 409; one that arrives after a newer one already
// started answers 409 at once. Requests without a number (scripts) are numbered by their arrival.
#pragma once
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "synth/cancel.h"

namespace server {

class PreviewSupersession {
 public:
  // At most `max_pages` pages are remembered; the one unused longest is forgotten (its running
  // preview, if any, then finishes: it can no longer be superseded).
  explicit PreviewSupersession(size_t max_pages = 64) : max_pages_(max_pages) {}

  // Preview `seq` of `page` starts (seq 0: the next number, by arrival). Cancels the page's
  // running older preview. Returns the new preview's token, or null when the page already started
  // a preview numbered `seq` or later (this one is stale).
  std::shared_ptr<synth::CancelToken> begin(const std::string& page, uint64_t seq);

 private:
  struct Page {
    uint64_t newest = 0;                          // the highest number started
    std::shared_ptr<synth::CancelToken> running;  // its token (cancelling a finished one: no-op)
    uint64_t used = 0;                            // when it last began a preview
  };
  std::mutex mu_;
  std::map<std::string, Page> pages_;
  uint64_t clock_ = 0;
  size_t max_pages_;
};

}  // namespace server
