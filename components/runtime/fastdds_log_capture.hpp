#pragma once

#include <string>
#include <vector>

namespace icosa::components::runtime {

// Fast DDS prints its log on stdout by default, in colour, where it mixes with what a command
// prints there (`icosa node list --json` read garbage when a handshake failed). From this call
// on, for the whole process, each warning and error is one line on stderr ("fastdds:
// SECURITY error: ..."), and an error while a FastddsLogCapture lives goes to the capture
// instead. Every participant calls it before it is made; calling it again changes nothing.
void route_fastdds_log_to_stderr();

// Collects the Error entries Fast DDS logs while an instance lives, so that a refusal (a
// participant Fast DDS will not create, say) can be told in one line: by its owner, in its
// words, and not printed by Fast DDS too.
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
