// Corrupt tables: every kind of damage to a copy of the default table (missing or reshaped datasets,
// non-finite and implausible values, bad attributes, truncation, a flipped bit in any dataset's values) is rejected as
// bad_table by AsperityTable::open, AsperityTable::from_image and `adhroll info --table` (exit 2), with a message
// naming the file and what is wrong; nothing is half-loaded. Tags [reliability][table][corrupt].
//
// Paths come from CMake: ADHROLL_CLI (the built adhroll), ADHROLL_DEFAULT_TABLE_PATH (tables/default.h5).
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "adhroll/detail/schema.hpp"
#include "adhroll/error.hpp"
#include "adhroll/table.hpp"
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::check_error;
using adhroll::testing::read_bytes;
using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using adhroll::testing::TempDir;
using adhroll::testing::write_bytes;
namespace fs = std::filesystem;

namespace {
const std::string cli_exe = ADHROLL_CLI;
const std::string default_table = ADHROLL_DEFAULT_TABLE_PATH;
}  // namespace

namespace {

void h5_check(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("test HDF5 call failed: " + what);
}
hid_t h5_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("test HDF5 call failed: " + what);
  return id;
}

/// A writable HDF5 file for damaging a copy of a table. Every edit of a dataset's values rewrites its
/// checksum (reseal), so that the loader's other checks are what reject it; the checksum itself is tested
/// by the flipped-byte cases.
struct H5Edit {
  hid_t f;
  explicit H5Edit(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    f = h5_id(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open " + path);
  }
  ~H5Edit() { H5Fclose(f); }

  std::vector<hsize_t> dims(const std::string& ds) const {
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> out(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, out.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return out;
  }
  /// Writes one element (by flat index, row-major) of a floating-point dataset.
  void set_element(const std::string& ds, hsize_t flat, double v) {
    const std::vector<hsize_t> dm = dims(ds);
    std::vector<hsize_t> coord(dm.size());
    for (std::size_t k = dm.size(); k-- > 0;) {
      coord[k] = flat % dm[k];
      flat /= dm[k];
    }
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t fs_ = H5Dget_space(d);
    h5_check(H5Sselect_elements(fs_, H5S_SELECT_SET, 1, coord.data()), "select");
    const hsize_t one = 1;
    const hid_t ms = H5Screate_simple(1, &one, nullptr);
    h5_check(H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs_, H5P_DEFAULT, &v), "write element of " + ds);
    H5Sclose(ms);
    H5Sclose(fs_);
    H5Dclose(d);
    reseal(ds);
  }
  /// Rewrites the xxh3_64 attribute of a 64-bit float or integer dataset from its current values.
  void reseal(const std::string& ds) {
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t t = H5Dget_type(d);
    const bool is_float = H5Tget_class(t) == H5T_FLOAT;
    const bool is_64 = H5Tget_size(t) == 8;
    H5Tclose(t);
    hsize_t n = 1;
    for (hsize_t k : dims(ds)) n *= k;
    std::vector<unsigned char> bytes(static_cast<std::size_t>(n) * 8);
    if (is_64)
      h5_check(H5Dread(d, is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()),
               "read " + ds);
    H5Dclose(d);
    if (is_64) string_attr(ds, detail::schema::attr_checksum, detail::schema::xxh3_64_hex(bytes.data(), bytes.size()));
  }
  void remove(const std::string& link) { h5_check(H5Ldelete(f, link.c_str(), H5P_DEFAULT), "delete " + link); }
  /// Replaces a dataset by one of another shape and type (filled with `fill`).
  void replace(const std::string& ds, const std::vector<hsize_t>& dm, double fill, hid_t file_type = H5T_IEEE_F64LE) {
    remove(ds);
    hsize_t n = 1;
    for (hsize_t d : dm) n *= d;
    std::vector<double> v(static_cast<std::size_t>(n), fill);
    const hid_t s = H5Screate_simple(static_cast<int>(dm.size()), dm.data(), nullptr);
    const hid_t d =
        h5_id(H5Dcreate2(f, ds.c_str(), file_type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + ds);
    h5_check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "write " + ds);
    H5Dclose(d);
    H5Sclose(s);
    reseal(ds);
  }
  void remove_attr(const std::string& obj, const std::string& attr) {
    h5_check(H5Adelete_by_name(f, obj.c_str(), attr.c_str(), H5P_DEFAULT), "delete attribute " + attr);
  }
  template <class Write>
  void put_attr(const std::string& obj, const std::string& attr, hid_t type, Write&& write) {
    if (H5Aexists_by_name(f, obj.c_str(), attr.c_str(), H5P_DEFAULT) > 0) remove_attr(obj, attr);
    const hid_t s = H5Screate(H5S_SCALAR);
    const hid_t a =
        h5_id(H5Acreate_by_name(f, obj.c_str(), attr.c_str(), type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              "create attribute " + attr);
    write(a);
    H5Aclose(a);
    H5Sclose(s);
  }
  void string_attr(const std::string& obj, const std::string& attr, const std::string& value) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, value.size());
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    put_attr(obj, attr, t, [&](hid_t a) { h5_check(H5Awrite(a, t, value.data()), "write " + attr); });
    H5Tclose(t);
  }
  void vlen_string_attr(const std::string& obj, const std::string& attr, const std::string& value) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const char* p = value.c_str();
    put_attr(obj, attr, t, [&](hid_t a) { h5_check(H5Awrite(a, t, &p), "write " + attr); });
    H5Tclose(t);
  }
  void int_attr(const std::string& obj, const std::string& attr, long long v) {
    put_attr(obj, attr, H5T_STD_I64LE, [&](hid_t a) { h5_check(H5Awrite(a, H5T_NATIVE_LLONG, &v), "write " + attr); });
  }
  void double_attr(const std::string& obj, const std::string& attr, double v) {
    put_attr(obj, attr, H5T_IEEE_F64LE,
             [&](hid_t a) { h5_check(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), "write " + attr); });
  }
};

struct Corruption {
  std::string name;
  std::function<void(const std::string& path)> make;  // writes the damaged file at path
  std::vector<std::string> needles;                   // each must appear in the message (file and image)
  std::vector<std::string> any_of;                    // at least one must appear (if not empty)
};

std::vector<Corruption> corruptions(const TableInfo& good) {
  std::vector<Corruption> v;
  const auto copy_then = [](std::function<void(H5Edit&)> edit) {
    return [edit](const std::string& p) {
      fs::copy_file(default_table, p, fs::copy_options::overwrite_existing);
      H5Edit e(p);
      edit(e);
    };
  };
  const std::vector<std::string> not_hdf5 = {"not an HDF5 file", "not a valid HDF5 file image", "cannot be opened",
                                             "empty file image"};
  // Random bytes, with and without the HDF5 signature in front.
  for (std::size_t n : {1u, 512u, 4096u, 100000u}) {
    v.push_back({"random bytes (" + std::to_string(n) + ")",
                 [n](const std::string& p) {
                   std::mt19937 rng(static_cast<unsigned>(n));
                   std::vector<unsigned char> b(n);
                   for (auto& x : b) x = static_cast<unsigned char>(rng());
                   write_bytes(p, b);
                 },
                 {},
                 not_hdf5});
  }
  v.push_back({"HDF5 signature then random bytes",
               [](const std::string& p) {
                 std::mt19937 rng(7);
                 std::vector<unsigned char> b = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
                 for (int i = 0; i < 4000; ++i) b.push_back(static_cast<unsigned char>(rng()));
                 write_bytes(p, b);
               },
               {},
               not_hdf5});
  v.push_back({"a text file",
               [](const std::string& p) {
                 const std::string t = "gamma_bar_min = 1e-05\n";
                 write_bytes(p, reinterpret_cast<const unsigned char*>(t.data()), t.size());
               },
               {},
               not_hdf5});
  // Truncations.
  const std::size_t size = static_cast<std::size_t>(fs::file_size(default_table));
  for (std::size_t cut : {std::size_t(0), std::size_t(8), std::size_t(100), std::size_t(1000), std::size_t(4096),
                          size / 2, size - 4096, size - 1}) {
    v.push_back({"truncated to " + std::to_string(cut) + " bytes",
                 [cut](const std::string& p) {
                   std::vector<unsigned char> b = read_bytes(default_table);
                   b.resize(cut);
                   write_bytes(p, b);
                 },
                 {},
                 not_hdf5});
  }
  // A valid HDF5 file that is not an adhroll table.
  // A foreign HDF5 file in the old format (superblock 0, HDF5's default) and in the 1.8+ format.
  for (const bool modern : {false, true})
    v.push_back(
        {modern ? "an HDF5 1.8-format file with no adhroll attributes" : "an HDF5 file with no adhroll attributes",
         [modern](const std::string& p) {
           H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
           const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
           if (modern) H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
           const hid_t f = h5_id(H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create");
           H5Pclose(fapl);
           const hsize_t n = 10;
           const hid_t s = H5Screate_simple(1, &n, nullptr);
           const hid_t d = H5Dcreate2(f, "/temperature", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
           const std::vector<double> x(10, 300.0);
           H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
           H5Dclose(d);
           H5Sclose(s);
           H5Fclose(f);
         },
         {modern ? "missing attribute 'format'" : "superblock version 0"},
         {}});
  v.push_back({"format attribute of another format",
               copy_then([](H5Edit& e) { e.string_attr("/", "format", "netcdf4"); }),
               {"'netcdf4'", "not an adhroll table"},
               {}});
  v.push_back({"format attribute as a variable-length string",
               copy_then([](H5Edit& e) { e.vlen_string_attr("/", "format", "adhroll-table"); }),
               {"'format'", "fixed-length string"},
               {}});
  v.push_back({"format attribute as a number",
               copy_then([](H5Edit& e) { e.double_attr("/", "format", 1.0); }),
               {"'format'"},
               {}});
  // Versions.
  v.push_back({"format_version 1 (the old format)",
               copy_then([](H5Edit& e) { e.int_attr("/", "format_version", 1); }),
               {"format_version 1 is not supported", "old format", "regenerate"},
               {}});
  for (long long ver : {0LL, 3LL, -1LL, 1000000LL})
    v.push_back({"format_version " + std::to_string(ver),
                 copy_then([ver](H5Edit& e) { e.int_attr("/", "format_version", ver); }),
                 {"format_version " + std::to_string(ver) + " is not supported"},
                 {}});
  v.push_back({"format_version as a string",
               copy_then([](H5Edit& e) { e.string_attr("/", "format_version", "1"); }),
               {"'format_version'", "not a scalar"},
               {}});
  v.push_back({"format_version missing",
               copy_then([](H5Edit& e) { e.remove_attr("/", "format_version"); }),
               {"missing attribute 'format_version'"},
               {}});
  // Spec and its hash.
  v.push_back({"spec modified",
               copy_then([&good](H5Edit& e) { e.string_attr("/", "spec", good.spec + "octave_degree = 9\n"); }),
               {"spec_hash " + good.spec_hash, "does not match"},
               {}});
  v.push_back({"spec_hash modified",
               copy_then([](H5Edit& e) { e.string_attr("/", "spec_hash", "0123456789abcdef"); }),
               {"spec_hash 0123456789abcdef", "does not match"},
               {}});
  v.push_back(
      {"spec missing", copy_then([](H5Edit& e) { e.remove_attr("/", "spec"); }), {"missing attribute 'spec'"}, {}});
  // Missing datasets and groups.
  for (const std::string ds :
       {"/grid/gamma_bar", "/grid/p0_bar", "/grid/c_l", "/grid/pull_off", "/family/lambda", "/family/coefficients"})
    v.push_back({"missing " + ds, copy_then([ds](H5Edit& e) { e.remove(ds); }), {"missing dataset '" + ds + "'"}, {}});
  v.push_back(
      {"missing group /family", copy_then([](H5Edit& e) { e.remove("/family"); }), {"missing dataset '/family/"}, {}});
  // Wrong shapes and types.
  const hsize_t ng = good.n_gamma, np = good.n_p0, nl = good.n_lambda, no = good.n_octaves,
                nk = static_cast<hsize_t>(good.octave_degree) + 1;
  v.push_back({"/grid/dw with a wrong shape",
               copy_then([=](H5Edit& e) {
                 e.replace("/grid/dw", {ng, np + 1}, 1.0);
               }),
               {"'/grid/dw'", "must have shape"},
               {}});
  v.push_back({"/grid/c_r transposed",
               copy_then([=](H5Edit& e) {
                 e.replace("/grid/c_r", {np, ng}, -0.01);
               }),
               {"'/grid/c_r'", "must have shape"},
               {}});
  v.push_back({"/grid/lambda 1-D",
               copy_then([=](H5Edit& e) { e.replace("/grid/lambda", {ng * np}, 1.0); }),
               {"'/grid/lambda'", "must have shape"},
               {}});
  v.push_back({"/grid/p0_bar 2-D",
               copy_then([=](H5Edit& e) {
                 e.replace("/grid/p0_bar", {np, 1}, 0.1);
               }),
               {"'/grid/p0_bar'", "must be 1-D"},
               {}});
  v.push_back({"/family/coefficients with 3 functions",
               copy_then([=](H5Edit& e) {
                 e.replace("/family/coefficients", {no, nl, 3, nk}, 0.0);
               }),
               {"'/family/coefficients'", "must have shape"},
               {}});
  v.push_back({"/family/coefficients with one lambda too few",
               copy_then([=](H5Edit& e) {
                 e.replace("/family/coefficients", {no, nl - 1, 2, nk}, 0.0);
               }),
               {"'/family/coefficients'", "must have shape"},
               {}});
  v.push_back({"/family/coefficients with one octave too few",
               copy_then([=](H5Edit& e) {
                 e.replace("/family/coefficients", {no - 1, nl, 2, nk}, 0.0);
               }),
               {"'/family/coefficients'", "must have shape"},
               {}});
  v.push_back({"/family/coefficients of degree 30",
               copy_then([=](H5Edit& e) {
                 e.replace("/family/coefficients", {no, nl, 2, 31}, 0.0);
               }),
               {"'/family/coefficients'", "must have shape"},
               {}});
  v.push_back({"/grid/lambda stored as integers",
               copy_then([=](H5Edit& e) {
                 e.replace("/grid/lambda", {ng, np}, 1.0, H5T_STD_I32LE);
               }),
               {"'/grid/lambda'", "float"},
               {}});
  v.push_back(
      {"nodes_below one too many",
       copy_then([&good](H5Edit& e) { e.int_attr("/family", "nodes_below", static_cast<long long>(good.n_lambda)); }),
       {"'/family/lambda'", "nodes_below + nodes_above"},
       {}});
  v.push_back({"nodes_above below a stencil",
               copy_then([](H5Edit& e) { e.int_attr("/family", "nodes_above", 3); }),
               {"'nodes_above'", "3", "[8, "},
               {}});
  v.push_back({"octave_hi out of range",
               copy_then([](H5Edit& e) { e.int_attr("/family", "octave_hi", 5000); }),
               {"'octave_hi'", "5000"},
               {}});
  v.push_back({"octave_hi too low for c_max",
               copy_then([=](H5Edit& e) {
                 e.int_attr("/family", "octave_hi", -60 + static_cast<long long>(no) - 3);
                 e.replace("/family/coefficients", {no - 3, nl, 2, nk}, 0.0);
               }),
               {"'/family/coefficients'", "does not reach c_max_over_rho"},
               {}});
  // Non-finite values and broken axes.
  v.push_back({"NaN in /family/coefficients",
               copy_then([](H5Edit& e) { e.set_element("/family/coefficients", 12345, std::nan("")); }),
               {"'/family/coefficients' has a non-finite value at flat index 12345"},
               {}});
  v.push_back({"+inf in /family/coefficients (last element)",
               copy_then([=](H5Edit& e) { e.set_element("/family/coefficients", no * nl * 2 * nk - 1, HUGE_VAL); }),
               {"'/family/coefficients' has a non-finite value at flat index " + std::to_string(no * nl * 2 * nk - 1)},
               {}});
  v.push_back({"1e200 in /family/coefficients",
               copy_then([](H5Edit& e) { e.set_element("/family/coefficients", 777, 1e200); }),
               {"'/family/coefficients'", "implausible value 1e+200", "flat index 777"},
               {}});
  v.push_back({"NaN in /grid/c_l",
               copy_then([=](H5Edit& e) { e.set_element("/grid/c_l", 3 * np + 4, std::nan("")); }),
               {"'/grid/c_l' has a non-finite value at flat index " + std::to_string(3 * np + 4)},
               {}});
  v.push_back({"-inf in /grid/dw",
               copy_then([](H5Edit& e) { e.set_element("/grid/dw", 0, -HUGE_VAL); }),
               {"'/grid/dw' has a non-finite value at flat index 0"},
               {}});
  v.push_back({"NaN in /grid/gamma_bar",
               copy_then([](H5Edit& e) { e.set_element("/grid/gamma_bar", 1, std::nan("")); }),
               {"'/grid/gamma_bar' has a non-finite value at flat index 1"},
               {}});
  v.push_back({"NaN in /family/lambda",
               copy_then([](H5Edit& e) { e.set_element("/family/lambda", 2, std::nan("")); }),
               {"'/family/lambda' has a non-finite value at flat index 2"},
               {}});
  v.push_back({"/grid/p0_bar not increasing",
               copy_then([](H5Edit& e) { e.set_element("/grid/p0_bar", 1, 1e-9); }),
               {"'/grid/p0_bar' is not strictly increasing at index 1"},
               {}});
  v.push_back({"/grid/gamma_bar negative",
               copy_then([](H5Edit& e) { e.set_element("/grid/gamma_bar", 0, -1.0); }),
               {"'/grid/gamma_bar' starts at -1"},
               {}});
  v.push_back({"/family/lambda node off its xi grid",
               copy_then([](H5Edit& e) { e.set_element("/family/lambda", 3, 0.5); }),
               {"'/family/lambda' node 3 = 0.5", "is not at xi"},
               {}});
  v.push_back({"/family/lambda node 0 not lambda_1",
               copy_then([](H5Edit& e) { e.set_element("/family/lambda", 0, 0.9); }),
               {"node 0 of '/family/lambda'", "fold switch"},
               {}});
  // Attributes of the family and the domain.
  v.push_back({"xi_step negative",
               copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", -0.01); }),
               {"'xi_step'", "-0.01"},
               {}});
  v.push_back({"xi_step NaN",
               copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", std::nan("")); }),
               {"'xi_step'", "nan"},
               {}});
  v.push_back({"xi_step changed",
               copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", 0.2); }),
               {"'/family/lambda'", "is not at xi"},
               {}});
  v.push_back({"xi_step missing",
               copy_then([](H5Edit& e) { e.remove_attr("/family", "xi_step"); }),
               {"missing attribute 'xi_step' on '/family'"},
               {}});
  v.push_back({"lambda_1 out of range",
               copy_then([](H5Edit& e) { e.double_attr("/family", "lambda_1", 70.0); }),
               {"'lambda_1'", "70"},
               {}});
  v.push_back({"octave_lo changed",
               copy_then([](H5Edit& e) { e.int_attr("/family", "octave_lo", -50); }),
               {"'octave_lo'", "-50", "[-60, -60]"},
               {}});
  v.push_back({"c_max_over_rho above 10",
               copy_then([](H5Edit& e) { e.double_attr("/", "c_max_over_rho", 20.0); }),
               {"'c_max_over_rho'"},
               {}});
  v.push_back({"c_max_over_rho NaN",
               copy_then([](H5Edit& e) { e.double_attr("/", "c_max_over_rho", std::nan("")); }),
               {"'c_max_over_rho'"},
               {}});
  return v;
}

}  // namespace

TEST_CASE("every corrupt table is rejected as bad_table by open, from_image and the CLI (exit 2)",
          "[reliability][table][corrupt]") {
  TempDir tmp;
  const TableInfo good = AsperityTable::open(default_table).info();
  const std::vector<Corruption> cs = corruptions(good);
  REQUIRE(cs.size() >= 50);
  int i = 0;
  for (const Corruption& c : cs) {
    const std::string path = tmp / ("corrupt-" + std::to_string(i++) + ".h5");
    INFO("corruption: " << c.name << " (" << path << ")");
    REQUIRE_NOTHROW(c.make(path));
    const std::vector<unsigned char> bytes = read_bytes(path);
    const std::string image_name = "image:" + c.name;
    const auto check_message = [&](const std::string& what, const std::string& source) {
      INFO("message: " << what);
      CHECK_THAT(what, Catch::Matchers::Contains(source));  // names the file (or image)
      for (const std::string& n : c.needles) CHECK_THAT(what, Catch::Matchers::Contains(n));
      if (!c.any_of.empty()) {
        bool found = false;
        for (const std::string& n : c.any_of) found = found || what.find(n) != std::string::npos;
        CHECK(found);
      }
    };
    // Nothing half-loaded: a AsperityTable that held a good table still holds it after a failed load.
    AsperityTable t = AsperityTable::embedded();
    for (int via = 0; via < 2; ++via) {
      INFO((via == 0 ? "AsperityTable::open" : "AsperityTable::from_image"));
      bool threw = false;
      try {
        t = via == 0 ? AsperityTable::open(path) : AsperityTable::from_image(bytes.data(), bytes.size(), image_name);
      } catch (const adhroll::Error& e) {
        threw = true;
        CHECK(static_cast<int>(e.kind()) == static_cast<int>(ErrorKind::bad_table));
        check_message(e.what(), via == 0 ? path : image_name);
      } catch (const std::exception& e) {
        FAIL_CHECK("not an adhroll::Error: " << e.what());
        threw = true;
      }
      CHECK(threw);
      CHECK(t.info().source == "embedded:default");
    }
    const RunResult r = run_program(cli_exe, {"info", "--table", path});
    INFO("stderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    check_message(r.err, path);
  }
  // No HDF5 object (file, dataset, attribute) was left open by any of the failed loads.
  CHECK(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);
  // And the library still loads a good table afterwards.
  CHECK(AsperityTable::open(default_table).info().n_lambda == good.n_lambda);
}

// The error policy asks every message to name the offending value and the valid range (and the loader
// to name the dataset). These corruptions are rejected (above), but their messages say less.
TEST_CASE("corrupt-table messages name the dataset and the offending value", "[reliability][table][corrupt]") {
  TempDir tmp;
  struct Case {
    std::string name;
    std::function<void(H5Edit&)> edit;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {"/grid/gamma_bar negative",
       [](H5Edit& e) { e.set_element("/grid/gamma_bar", 0, -1.0); },
       {"'/grid/gamma_bar'", "-1"}},
      {"/grid/p0_bar zero", [](H5Edit& e) { e.set_element("/grid/p0_bar", 0, 0.0); }, {"'/grid/p0_bar'"}},
      {"xi_step negative", [](H5Edit& e) { e.double_attr("/family", "xi_step", -0.01); }, {"'xi_step'", "-0.01"}},
      {"xi_step 7", [](H5Edit& e) { e.double_attr("/family", "xi_step", 7.0); }, {"'xi_step'", "7", "(0, 2]"}},
      {"c_max_over_rho 20", [](H5Edit& e) { e.double_attr("/", "c_max_over_rho", 20.0); }, {"'c_max_over_rho'", "20"}},
  };
  int i = 0;
  for (const Case& c : cases) {
    INFO("corruption: " << c.name);
    const std::string p = tmp / ("m" + std::to_string(i++) + ".h5");
    fs::copy_file(default_table, p);
    {
      H5Edit e(p);
      c.edit(e);
    }
    check_error([&] { (void)AsperityTable::open(p); }, ErrorKind::bad_table, c.needles);
  }
}

TEST_CASE("adhroll asperity --table with a corrupt file exits 2", "[reliability][table][corrupt][cli]") {
  TempDir tmp;
  const std::string p = tmp / "truncated.h5";
  std::vector<unsigned char> b = read_bytes(default_table);
  b.resize(b.size() / 3);
  write_bytes(p, b);
  const RunResult r = run_program(cli_exe, {"asperity", "--gamma", "0.01", "--p0", "0.1", "--table", p, "--c", "0.5"});
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(p));
}

// A flipped byte in a dataset's payload keeps every value finite and the shapes intact: only a checksum
// can see it. Every dataset carries an XXH3-64 checksum of its values, verified at load.
TEST_CASE("a flipped byte in the payload of /family/coefficients is detected",
          "[reliability][table][corrupt][checksum]") {
  TempDir tmp;
  std::vector<unsigned char> b = read_bytes(default_table);
  const std::size_t at = b.size() / 2;  // inside /family/coefficients, which holds ~99% of the file
  b[at] ^= 0x01;                        // the lowest mantissa bit of some byte: a finite, plausible value
  const std::string p = tmp / "flipped.h5";
  write_bytes(p, b);
  CHECK_THROWS_AS(AsperityTable::open(p), adhroll::Error);
  CHECK_THROWS_AS(AsperityTable::from_image(b.data(), b.size(), "image:flipped"), adhroll::Error);
}

namespace {
struct Payload {
  std::string name;
  haddr_t offset;
  hsize_t bytes;
};
herr_t collect_payload(hid_t g, const char* name, const H5L_info_t*, void* out) {
  const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return 0;  // a group
  static_cast<std::vector<Payload>*>(out)->push_back(
      {std::string("/") + name, H5Dget_offset(d), H5Dget_storage_size(d)});
  H5Dclose(d);
  return 0;
}
}  // namespace

TEST_CASE("a flipped bit in any dataset's values is refused by that dataset's checksum",
          "[reliability][table][corrupt][checksum]") {
  TempDir tmp;
  std::vector<Payload> payloads;
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = h5_id(H5Fopen(default_table.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
    h5_check(H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, collect_payload, &payloads), "visit");
    H5Fclose(f);
  }
  REQUIRE(payloads.size() >= 10);
  const std::vector<unsigned char> good = read_bytes(default_table);
  for (const Payload& pl : payloads) {
    INFO("dataset " << pl.name);
    REQUIRE(pl.offset != HADDR_UNDEF);  // contiguous, unfiltered: the values sit at one offset
    REQUIRE(pl.offset + pl.bytes <= good.size());
    std::vector<unsigned char> b = good;
    b[pl.offset + pl.bytes / 2] ^= 0x01;  // one bit of one value in the middle of the dataset
    const std::string p = tmp / "flipped.h5";
    write_bytes(p, b);
    const std::vector<std::string> needles = {"'" + pl.name + "'", "fails its checksum"};
    check_error([&] { (void)AsperityTable::open(p); }, ErrorKind::bad_table, needles);
    check_error([&] { (void)AsperityTable::from_image(b.data(), b.size(), "image:flipped"); }, ErrorKind::bad_table,
                needles);
  }
}
