#pragma once
// agtrack live / agtrack plant (private to the CLI).

#include <ostream>
#include <string>
#include <vector>

namespace agtrack::cli {

int liveCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int plantCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace agtrack::cli
