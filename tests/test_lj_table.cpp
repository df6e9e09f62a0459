// Tests of the Lennard-Jones table (tables/README.md, "The Lennard-Jones table"): the default table and its spec,
// validation at load, bound materials against the exact model, bad input, batch calls, and the generator's spec.
// Tags [lj][table].
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/lennard_jones.hpp"
#include "adhroll/lj_table.hpp"
#include "adhroll/table.hpp"
#include "lj_build.hpp"
#include "lj_table_data.hpp"
#include "spec.hpp"

using namespace adhroll;

namespace {

using boost::math::double_constants::pi;
const double qnan = std::numeric_limits<double>::quiet_NaN();

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double gamma_for_mu(double mu, double p0) {
  return p0 * p0 * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);
}

/// The error of a bad table, or "" if it loads.
std::string load_error(const std::string& path) {
  try {
    (void)LJTable::open(path);
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::bad_table);
    return e.what();
  }
  return "";
}

/// A copy of the default table with one change made through the writer.
template <class Change>
std::string tampered(const std::string& name, Change change) {
  detail::lj::TableData t = detail::lj::load_table(h5::File::open_read(ADHROLL_LJ_TABLE_PATH));
  change(t);
  const std::string path = std::string(ADHROLL_TEST_TMP) + "/" + name + ".h5";
  {
    h5::File f = h5::File::create(path);
    detail::lj::write_table(f, t.family, t.nodes, t.info.spec, t.info.created);
  }
  return path;
}

}  // namespace

TEST_CASE("LJ table: the default table, from its file and embedded, with its spec and domain", "[lj][table]") {
  const LJTable file = LJTable::open(ADHROLL_LJ_TABLE_PATH), emb = LJTable::embedded();
  for (const LJTable* t : {&file, &emb}) {
    const LJTableInfo& in = t->info();
    CHECK(in.format == "adhroll-lj-table");
    CHECK(in.format_version == 1);
    CHECK(in.spec == read_file(ADHROLL_LJ_SPEC_PATH));  // the committed spec made the committed table
    CHECK(in.degree == 12);
    CHECK(t->domain().mu_min == 0.05);
    CHECK(t->domain().mu_max == 10.0);
    CHECK(t->domain().delta_max == 65536.0);
    CHECK(t->domain().delta_cut ==
          Approx(1.0 - std::sqrt(8.0 / 3.0 / LennardJonesCurve::tail_tolerance)).epsilon(1e-9));
  }
  CHECK(emb.info().source == "embedded:lennard_jones");
  CHECK(file.info().spec_hash == emb.info().spec_hash);
  // The spec reads back as itself, and states law = lj.
  const gen::LJSpec s = gen::parse_lj_spec(read_file(ADHROLL_LJ_SPEC_PATH), "tables/lennard_jones.spec");
  CHECK(s.canonical() == read_file(ADHROLL_LJ_SPEC_PATH));
  CHECK(gen::is_lj_spec(s.canonical()));
}

TEST_CASE("LJ table: corrupt, tampered or foreign files are refused naming the dataset", "[lj][table]") {
  CHECK(load_error(ADHROLL_DEFAULT_TABLE_PATH).find("not a Lennard-Jones table") != std::string::npos);
  try {
    (void)AsperityTable::open(ADHROLL_LJ_TABLE_PATH);
    FAIL("the Maugis-Dugdale loader took a Lennard-Jones table");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("not an adhroll table") != std::string::npos);
  }
  CHECK(load_error(tampered("lj_nodes", [](detail::lj::TableData& t) {
          t.family.mu[3] *= 1.001;
        })).find("'/family/mu' node 3") != std::string::npos);
  CHECK(load_error(tampered("lj_domain", [](detail::lj::TableData& t) {
          t.family.mu_max = 18.0;
        })).find("centred stencil") != std::string::npos);
  CHECK(load_error(tampered("lj_nan", [](detail::lj::TableData& t) {
          t.family.coeffs[100] = qnan;
        })).find("'/family/coefficients' has the implausible value nan") != std::string::npos);
  CHECK(load_error(tampered("lj_short", [](detail::lj::TableData& t) {
          t.family.delta_max = 1e6;
        })).find("does not reach") != std::string::npos);
  // A flipped value in a dataset (written without its checksum changing) is a failed checksum, and a spec hash
  // that is not the stored spec's is refused.
  const std::string path = tampered("lj_bits", [](detail::lj::TableData&) {});
  const std::string hashed = tampered("lj_hash", [](detail::lj::TableData&) {});
  {
    const hid_t f = H5Fopen(hashed.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    H5Adelete(f, "spec_hash");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 16);
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(f, "spec_hash", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, type, "0123456789abcdef");
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(f);
  }
  CHECK(load_error(hashed).find("spec_hash 0123456789abcdef does not match the stored spec") != std::string::npos);
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const hid_t d = H5Dopen2(f, "/family/sigma_a", H5P_DEFAULT);
    std::vector<double> v;
    const hid_t space = H5Dget_space(d);
    v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    v[5] = std::nextafter(v[5], 1e9);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  CHECK(load_error(path).find("'/family/sigma_a' fails its checksum") != std::string::npos);
}

TEST_CASE("LJ table: bound materials match the exact model", "[lj][table]") {
  // The accuracy target is 1e-8, normalised as adhroll-report does (q by max(|q|, pi w rho), a by max(a,
  // sqrt(rho eps))), here at four mu across the domain (below the critical mu, at a small loop, and two large
  // ones), on both branches over the loop and above it; bench/results/REPORT.md measures it over the whole
  // domain. Next to a turning point the state is sensitive to the turning point's rounded position: the points
  // stay 1e-6 (relative to c) away from them.
  const LJTable t = LJTable::embedded();
  const double p0 = 0.1;
  for (const double mu : {0.3, 0.973, 3.0, 7.0}) {
    const Material m(gamma_for_mu(mu, p0), p0);
    const double eps = lj_range_over_rho(m.gamma_bar()), F = pi * m.work_over_Estar_rho(), A = std::sqrt(eps);
    // Up to c = 0.3 rho, or twice the loop's top (c_r + 2 eps <= 2 eps) where eps is large (small mu).
    const double top = std::max(0.3, 4.0 * eps);
    const ExactLJAsperity e(m, top);
    const LJTableAsperity a = t.asperity(m.gamma_bar(), m.p0_bar());
    CHECK(a.mu() == Approx(mu).epsilon(1e-14));
    CHECK(a.c_r().has_value() == e.c_r().has_value());
    if (e.c_r()) {
      CHECK(std::fabs(*a.c_r() - *e.c_r()) < 1e-8 * std::fabs(*e.c_r()));
      CHECK(std::fabs(*a.c_l() - *e.c_l()) < 1e-8 * std::fabs(*e.c_l()));
      CHECK(std::fabs(a.jump_in_state()->q_over_Estar_rho2 - e.jump_in_state()->q_over_Estar_rho2) < 1e-8 * F);
    }
    CHECK(std::fabs(a.dw() - e.dw()) < 1e-8 * std::max(e.dw(), F * eps));
    CHECK(std::fabs(a.pull_off() - e.pull_off()) < 1e-8 * F);
    const double lo = e.c_l().value_or(-2 * eps) - eps, hi = e.c_r().value_or(0.0) + 2 * eps;
    double worst = 0.0;
    for (int i = 0; i < 12; ++i) {
      const double c = i < 8 ? lo + (hi - lo) * (i + 0.37) / 8 : hi + (top - hi) * std::pow(0.1, 11 - i);
      for (const Branch b : {Branch::approach, Branch::withdrawal}) {
        const AsperityState x = a.state(b, c), y = e.state(b, c);
        CHECK(x.kind == y.kind);
        worst = std::max(
            {worst, std::fabs(x.q_over_Estar_rho2 - y.q_over_Estar_rho2) / std::max(std::fabs(y.q_over_Estar_rho2), F),
             std::fabs(x.a_over_rho - y.a_over_rho) / std::max(y.a_over_rho, A)});
      }
    }
    INFO("mu = " << mu << ": worst normalised error " << worst);
    CHECK(worst < 1e-8);
    // Below the cut both are free.
    CHECK(a.approach(1.01 * a.c_cut()).kind == ContactKind::none);
    CHECK(a.withdrawal(1.01 * a.c_cut()).q_over_Estar_rho2 == 0.0);
  }
}

TEST_CASE("LJ table: bad input names the value and the range", "[lj][table]") {
  const LJTable t = LJTable::embedded();
  const auto error_of = [](auto f) -> std::pair<ErrorKind, std::string> {
    try {
      f();
    } catch (const Error& e) {
      return {e.kind(), e.what()};
    }
    return {ErrorKind::internal, "no error"};
  };
  // mu = 20 (outside [0.05, 10]) and a non-finite material.
  auto [k1, m1] = error_of([&] { (void)t.asperity(gamma_for_mu(20.0, 0.1), 0.1); });
  CHECK(k1 == ErrorKind::out_of_domain);
  CHECK(m1.find("mu = 20") != std::string::npos);
  CHECK(m1.find("[0.05, 10]") != std::string::npos);
  auto [k2, m2] = error_of([&] { (void)t.asperity(qnan, 0.1); });
  CHECK(k2 == ErrorKind::bad_argument);
  const LJTableAsperity a = t.asperity(0.01, 0.1);
  CHECK(a.c_max_over_rho() == LJTableAsperity::max_c_over_rho);
  for (const double c : {qnan, 10.5, HUGE_VAL}) {
    auto [k, m] = error_of([&] { (void)a.approach(c); });
    CHECK(k == ErrorKind::bad_argument);
    CHECK(m.find("outside the supported range (-inf, 10]") != std::string::npos);
  }
  const double c[3] = {0.01, qnan, 0.02};
  double q[3] = {7, 7, 7};
  auto [kb, mb] = error_of([&] { a.withdrawal(c, 3, q, nullptr); });
  CHECK(kb == ErrorKind::bad_argument);
  CHECK(q[0] == 7);  // nothing written before the check
  // A table's c range: a small gammabar reaches only delta_max eps.
  const LJTableAsperity s = t.asperity(1e-5, 0.0305);
  CHECK(s.c_max_over_rho() == Approx(65536.0 * lj_range_over_rho(1e-5)).epsilon(1e-14));
}

TEST_CASE("LJ table: batch calls are the scalar calls, bit for bit", "[lj][table]") {
  const LJTableAsperity a = LJTable::embedded().asperity(0.002, 0.1);
  std::vector<double> c;
  for (int i = 0; i < 200; ++i) c.push_back(-0.02 + 0.3 * std::pow(i / 199.0, 3));
  std::vector<double> q(c.size()), s(c.size());
  for (const Branch b : {Branch::approach, Branch::withdrawal}) {
    (b == Branch::approach ? a.approach(c.data(), c.size(), q.data(), s.data())
                           : a.withdrawal(c.data(), c.size(), q.data(), s.data()));
    for (std::size_t i = 0; i < c.size(); ++i) {
      const AsperityState x = a.state(b, c[i]);
      CHECK(q[i] == x.q_over_Estar_rho2);
      CHECK(s[i] == x.a_over_rho);
    }
  }
}

TEST_CASE("LJ table: the generator's spec for law = lj, and the Maugis-Dugdale spec unchanged", "[lj][table]") {
  const auto error_of = [](const std::string& text) {
    try {
      (void)gen::parse_lj_spec(text, "s");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error_of("law = lj\nmu_max = 30\n").find("s:2: mu_max = 30 is outside the valid range [0.05, 10]") !=
        std::string::npos);
  CHECK(error_of("law = lj\nlambda_step = 0.1\n").find("unknown key 'lambda_step' for law = lj") != std::string::npos);
  CHECK(error_of("law = lj\nmu_min = 2\nmu_max = 1\n").find("mu_min must be below mu_max") != std::string::npos);
  CHECK(!gen::is_lj_spec(read_file(ADHROLL_DEFAULT_SPEC_PATH)));
  // law = md is the Maugis-Dugdale parser's, with the same canonical text as without it.
  const gen::Spec md = gen::parse_spec("law = md\n" + read_file(ADHROLL_DEFAULT_SPEC_PATH), "s");
  CHECK(md.canonical() == gen::Spec{}.canonical());
  try {
    (void)gen::parse_spec("law = xyz\n", "s");
    FAIL("law = xyz accepted");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("law = 'xyz' is not one of md, lj") != std::string::npos);
  }
}
