// Line-oriented text inputs (trajectories, waypoints): '#' starts a comment,
// blank lines are skipped, and every message names the source and line.
#pragma once

#include <functional>
#include <istream>
#include <string>

namespace gift {

// Calls fn(text, where) for each line of `in` that holds something besides a
// comment: `text` is the line with its comment removed, `where` is
// "<source_name> line <n>" (1-based) for error messages. Throws
// gift::InputError naming source_name if reading fails.
void for_each_data_line(std::istream& in, const std::string& source_name,
                        const std::function<void(const std::string& text, const std::string& where)>& fn);

}  // namespace gift
