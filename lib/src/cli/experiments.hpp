#pragma once
// The experiment commands of the CLI (private).

#include <ostream>
#include <string>
#include <vector>

namespace agtrack::cli {

int compareCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int sweepCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int monteCarloCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int robustnessCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// agtrack merge OUT: the report of the shards in OUT/shards, as the unsharded command writes it.
int mergeCommand(const std::vector<std::string>& args, std::ostream& out);

}  // namespace agtrack::cli
