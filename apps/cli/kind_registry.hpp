#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/config/config_error.hpp"
#include "sim/config/name_list.hpp"

namespace icosa::apps::cli {

// What a file's `kind:` selects (a policy loader, a learning loop), by name, in the order the
// kinds were added: so an unknown kind is one error that lists the known ones.
template <class Entry>
class KindRegistry {
 public:
  // `what` completes "kind K is not <what>"; `last_separator` joins the last two known names.
  KindRegistry(std::string what, std::string last_separator)
      : what_(std::move(what)), last_separator_(std::move(last_separator)) {}

  KindRegistry& add(std::string kind, Entry entry) {
    entries_.emplace_back(std::move(kind), std::move(entry));
    return *this;
  }

  // The entry of `kind`, read from `file`; a ConfigError naming the file and the known kinds.
  const Entry& find(const std::string& kind, const std::string& file) const {
    for (const auto& [name, entry] : entries_) {
      if (name == kind) return entry;
    }
    throw sim::config::ConfigError(file + ": kind " + kind + " is not " + what_ + " (" + names() +
                                   ")");
  }

  std::string names() const {
    std::vector<std::string> kinds;
    for (const auto& entry : entries_) kinds.push_back(entry.first);
    return sim::config::join_names(kinds, ", ", last_separator_);
  }

 private:
  std::string what_, last_separator_;
  std::vector<std::pair<std::string, Entry>> entries_;
};

}  // namespace icosa::apps::cli
