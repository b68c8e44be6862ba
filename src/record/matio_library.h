#pragma once
// libmatio, loaded when the first .mat file is written rather than linked:
// its HDF5 chain (curl, gnutls, krb5 and more) is 37 shared libraries, and
// linked it cost every reckon command about 7.5 ms of dynamic loading, half
// of its start-up, for one export format (docs/performance.md). The library
// is the one the build found (its soname, RECKON_MATIO_SONAME); <matio.h>
// gives the types and the signatures.
#include <matio.h>

#include <string>

namespace reckon::record {

struct MatioLibrary {
  decltype(&Mat_CreateVer) create_ver = nullptr;
  decltype(&Mat_Close) close = nullptr;
  decltype(&Mat_VarCreate) var_create = nullptr;
  decltype(&Mat_VarCreateStruct2) var_create_struct2 = nullptr;
  decltype(&Mat_VarSetCell) var_set_cell = nullptr;
  decltype(&Mat_VarSetStructFieldByIndex) var_set_struct_field_by_index = nullptr;
  decltype(&Mat_VarWrite) var_write = nullptr;
  decltype(&Mat_VarFree) var_free = nullptr;
};

// The functions, loaded once (thread-safe). InputError naming `field` when
// the library or one of its functions cannot be loaded (libmatio11 missing).
const MatioLibrary& matio_library(const std::string& field = "format");

}  // namespace reckon::record
