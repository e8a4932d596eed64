#include "components/runtime/message_time.hpp"

namespace icosa::components::runtime {

msg::Time to_message_time(Timestamp time) {
  constexpr std::int64_t per_second = 1'000'000'000;
  std::int64_t ns = time.count();
  std::int64_t sec = ns / per_second;
  std::int64_t rem = ns % per_second;
  if (rem < 0) {  // Keep nanosec in [0, 1e9) for times before the epoch.
    rem += per_second;
    sec -= 1;
  }
  msg::Time out;
  out.sec(static_cast<int32_t>(sec));
  out.nanosec(static_cast<uint32_t>(rem));
  return out;
}

Timestamp from_message_time(const msg::Time& time) {
  return Timestamp(static_cast<std::int64_t>(time.sec()) * 1'000'000'000 + time.nanosec());
}

double seconds_of(const msg::Time& time) { return to_seconds(from_message_time(time)); }

}  // namespace icosa::components::runtime
