#include "gift/core/text_lines.h"

#include "gift/core/error.h"

namespace gift {

void for_each_data_line(std::istream& in, const std::string& source_name,
                        const std::function<void(const std::string& text, const std::string& where)>& fn) {
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r\f\v") == std::string::npos) continue;
    fn(line, source_name + " line " + std::to_string(line_number));
  }
  if (in.bad()) throw InputError(source_name, "read failed");
}

}  // namespace gift
