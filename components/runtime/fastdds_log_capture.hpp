#pragma once

#include <string>
#include <vector>

namespace icosa::components::runtime {

// Collects the Error entries Fast DDS logs while an instance lives, so that a refusal (a
// participant Fast DDS will not create, say) can be told in one line. Fast DDS's own
// consumers (its default stdout one) keep printing everything as before.
class FastddsLogCapture {
 public:
  struct Entry {
    std::string category;  // e.g. "SECURITY"
    std::string message;   // on one line, without Fast DDS's source location
  };

  FastddsLogCapture();
  ~FastddsLogCapture();
  FastddsLogCapture(const FastddsLogCapture&) = delete;
  FastddsLogCapture& operator=(const FastddsLogCapture&) = delete;

  // The Error entries logged so far (Fast DDS's log queue flushed first), oldest first.
  std::vector<Entry> errors() const;

  // The most telling of them: the last one of `preferred_category`, else the last one; ""
  // when Fast DDS logged no error.
  std::string last_error(const std::string& preferred_category = "SECURITY") const;
};

}  // namespace icosa::components::runtime
