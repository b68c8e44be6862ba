// MATLAB .mat export through Debian's libmatio: a version 5 file (zlib
// compressed, what MATLAB's -v7 writes), which GNU Octave's and MATLAB's
// `load` read. Each table is a 1x1 struct whose fields are its columns:
// numbers as n x 1 double vectors (a NULL is NaN; integers are exact below
// 2^53), the seed as int64, text as n x 1 cell arrays of char row vectors
// (UTF-8). A struct `units` holds, per table, each column's unit as text.
// libmatio is loaded on first use (record/matio_library.h).
#include <limits>
#include <memory>

#include "common/error.h"
#include "record/export_table.h"
#include "record/matio_library.h"

namespace reckon::record::exporting {

namespace {

struct VarFree {
  void operator()(matvar_t* v) const { matio_library().var_free(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

Var checked(matvar_t* v, const std::string& what) {
  RECKON_DEMAND(v != nullptr, "libmatio creates the variable " + what);
  return Var(v);
}

Var char_row(const std::string& s) {
  size_t dims[2] = {1, s.size()};
  return checked(matio_library().var_create(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0), "text");
}

Var column_var(const Column& c) {
  const std::size_t n = c.size();
  size_t dims[2] = {n, 1};
  switch (c.type) {
    case ColumnType::real: {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = c.reals[i] ? *c.reals[i] : std::numeric_limits<double>::quiet_NaN();
      return checked(matio_library().var_create(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0), c.name);
    }
    case ColumnType::integer: {
      if (c.wide) {
        std::vector<std::int64_t> v(n);
        for (std::size_t i = 0; i < n; ++i) {
          RECKON_DEMAND(c.integers[i].has_value(), "export: a wide integer column has no NULL (the seed)");
          v[i] = *c.integers[i];
        }
        return checked(matio_library().var_create(nullptr, MAT_C_INT64, MAT_T_INT64, 2, dims, v.data(), 0), c.name);
      }
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i)
        v[i] = c.integers[i] ? static_cast<double>(*c.integers[i]) : std::numeric_limits<double>::quiet_NaN();
      return checked(matio_library().var_create(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0), c.name);
    }
    case ColumnType::text: {
      Var cell = checked(matio_library().var_create(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), c.name);
      for (std::size_t i = 0; i < n; ++i)
        matio_library().var_set_cell(cell.get(), static_cast<int>(i), char_row(c.texts[i]).release());
      return cell;
    }
  }
  RECKON_DEMAND(false, "export: every ColumnType is handled");
  return nullptr;
}

// A 1x1 struct with one field per name; fields(i) gives field i's value.
template <class Field>
Var struct_var(const std::string& name, const std::vector<std::string>& names, Field fields) {
  std::vector<const char*> f;
  for (const auto& n : names) f.push_back(n.c_str());
  f.push_back(nullptr);
  const size_t dims[2] = {1, 1};
  Var s = checked(matio_library().var_create_struct2(name.c_str(), 2, dims, f.data()), name);
  for (std::size_t i = 0; i < names.size(); ++i) matio_library().var_set_struct_field_by_index(s.get(), i, 0, fields(i).release());
  return s;
}

}  // namespace

void write_mat(const std::vector<Table>& tables, const std::string& path) {
  // The same checks and messages as the other formats (missing folder, a
  // folder as the path, no permission) before libmatio, which says only NULL.
  {
    std::ofstream probe = open_for_writing(path);
    finish_writing(probe, path);
  }
  const MatioLibrary& lib = matio_library();
  mat_t* mat = lib.create_ver(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw InputError("out", path, "cannot be written: libmatio could not create the file");
  const auto write = [&](matvar_t* v) {
    if (lib.var_write(mat, v, MAT_COMPRESSION_ZLIB) != 0) {
      lib.close(mat);
      throw InputError("out", path, std::string("cannot be written: libmatio failed writing ") + v->name);
    }
  };
  std::vector<std::string> table_names;
  for (const auto& t : tables) {
    std::vector<std::string> names;
    for (const auto& c : t.columns) names.push_back(c.name);
    Var s = struct_var(t.name, names, [&](std::size_t i) { return column_var(t.columns[i]); });
    write(s.get());
    table_names.push_back(t.name);
  }
  Var units = struct_var("units", table_names, [&](std::size_t k) {
    const Table& t = tables[k];
    std::vector<std::string> names;
    for (const auto& c : t.columns) names.push_back(c.name);
    return struct_var(t.name, names, [&](std::size_t i) { return char_row(t.columns[i].unit); });
  });
  write(units.get());
  if (lib.close(mat) != 0) throw InputError("out", path, "cannot be written: libmatio failed closing the file");
}

}  // namespace reckon::record::exporting
