// What fix adhroll/wall and fix adhroll/roll share as LAMMPS fixes: their common keywords, the asperity model
// (the law's table, or the exact model, chosen once through adhroll::AsperityModel::bind), their global vector and its
// restart data, init() and setup(). Each fix adds its own keywords, its per-radius cache and its forces.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <adhroll/model.hpp>
#include <adhroll/table.hpp>

#include "adhroll_lammps_common.h"

namespace adhroll_lammps {

class FixBase : public LAMMPS_NS::Fix {
 public:
  int setmask() override;
  void init() override;
  void setup(int) override;
  double compute_vector(int) override;
  void write_restart(FILE*) override;
  void restart(char*) override;

 protected:
  /// style: "adhroll/wall"; plane_keywords as CommonOptions takes them.
  FixBase(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style, std::vector<std::string> plane_keywords);
  /// "fix adhroll/wall", the start of every message.
  std::string command() const { return std::string("fix ") + style_; }
  /// Reads the keywords: the common ones here, any other through `extra(key, args)` (false: unknown; `more`
  /// names them for the message). Then opens the law's table (unless model exact) and sets the global vector's flags.
  template <class Extra>
  void parse(int narg, char** arg, Extra&& extra, const std::string& more) {
    ArgReader args(lmp, command(), narg, arg, 3);
    while (!args.done()) {
      const std::string key = args.word("a keyword");
      if (opt_.parse(key, args) || extra(key, args)) continue;
      args.fail("unknown keyword '" + key + "' (expected " + opt_.keywords() + more + ")");
    }
    opt_.finish(args, lmp);
    finish_parse();
  }
  /// The material gamma/(p0 rho), p0/E* bound from the fix's model source; throws adhroll::Error like
  /// AsperityModel::bind.
  adhroll::AsperityModel bind(double gamma_over_p0rho, double p0_over_Estar) const;
  /// The `use ...` hint the out-of-domain messages end with.
  static const char* hint() { return "use 'model exact' or 'fallback exact'"; }
  /// Collective, before the first force evaluation of a run: every atom of the group is usable.
  virtual void check_atoms() = 0;

  const char* style_;
  CommonOptions opt_;
  adhroll_lammps::ModelTables tables_;  // the law's table (none with model exact)
  GlobalVector vector_;

 private:
  void finish_parse();
};

}  // namespace adhroll_lammps
