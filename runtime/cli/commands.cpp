#include "commands.hpp"

#include <map>

#include "adhroll/exact.hpp"
#include "adhroll/detail/check.hpp"
#include "args.hpp"
#include "json.hpp"

namespace adhroll::cli {
namespace {

const std::map<std::string, CommandSpec>& command_specs() {
  static const std::map<std::string, CommandSpec> specs = {
      {"asperity", {{"gamma", "p0", "source", "table", "c"}, {}}},
  };
  return specs;
}

void write_state_pair(Json& j, double c, const AsperityState& r, const AsperityState& l) {
  j.open('{').field("c", c).field("q_r", r.q_over_Estar_rho2).field("a_r", r.a_over_rho);
  j.field("q_l", l.q_over_Estar_rho2).field("a_l", l.a_over_rho).close('}');
}

std::string asperity(const Args& a) {
  const std::string source = a.has("source") ? a.get("source") : "table";
  if (source != "exact" && source != "table")
    detail::fail(ErrorKind::bad_argument, "--source = '" + source + "' is invalid: use table or exact");
  const Material m(a.number("gamma"), a.number("p0"));
  const std::vector<double> cs = a.numbers("c");
  if (source == "table")
    detail::fail(ErrorKind::bad_argument, "--source table: no table is available yet; use --source exact");
  const ExactAsperity e(m);
  Json j;
  j.open('{').field("lambda", e.lambda()).field("c_r", e.c_r()).field("c_l", e.c_l());
  j.field("dw", e.dw()).field("pull_off", e.pull_off());
  j.key("points").open('[');
  for (double c : cs) write_state_pair(j, c, e.approach(c), e.withdrawal(c));
  j.close(']').close('}');
  return j.text();
}

}  // namespace

std::string run(int argc, const char* const* argv) {
  const Args a = parse(argc, argv, command_specs());
  if (a.command == "asperity") return asperity(a);
  detail::fail(ErrorKind::internal, "command '" + a.command + "' has no handler");
}

}  // namespace adhroll::cli
