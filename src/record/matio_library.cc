#include "record/matio_library.h"

#include <dlfcn.h>

#include <cstring>
#include <mutex>

#include "common/error.h"

namespace reckon::record {

namespace {

// dlsym gives an object pointer; copied into the function pointer (POSIX
// guarantees they have the same representation) rather than cast, which
// ISO C++ leaves conditionally supported.
template <class F>
void load(void* handle, const char* name, F& out, std::string& missing) {
  void* p = dlsym(handle, name);
  static_assert(sizeof p == sizeof out);
  std::memcpy(&out, &p, sizeof p);
  if (!p) missing += std::string(missing.empty() ? "" : ", ") + name;
}

}  // namespace

const MatioLibrary& matio_library(const std::string& field) {
  static MatioLibrary lib;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    // Never closed: the functions stay valid for the life of the process.
    void* h = dlopen(RECKON_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* why = dlerror();
      error = std::string("cannot load ") + RECKON_MATIO_SONAME + " (" + (why ? why : "unknown") +
              "); install libmatio (Debian: libmatio11) to write .mat files";
      return;
    }
    std::string missing;
    load(h, "Mat_CreateVer", lib.create_ver, missing);
    load(h, "Mat_Close", lib.close, missing);
    load(h, "Mat_VarCreate", lib.var_create, missing);
    load(h, "Mat_VarCreateStruct2", lib.var_create_struct2, missing);
    load(h, "Mat_VarSetCell", lib.var_set_cell, missing);
    load(h, "Mat_VarSetStructFieldByIndex", lib.var_set_struct_field_by_index, missing);
    load(h, "Mat_VarWrite", lib.var_write, missing);
    load(h, "Mat_VarFree", lib.var_free, missing);
    if (!missing.empty()) error = std::string(RECKON_MATIO_SONAME) + " has no " + missing;
  });
  if (!error.empty()) throw InputError(field, "mat", error);
  return lib;
}

}  // namespace reckon::record
