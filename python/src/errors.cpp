// SPDX-License-Identifier: GPL-3.0-or-later
#include "errors.hpp"

#include <nanobind/nanobind.h>

#include <exception>
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/options.hpp"

namespace smoothsketch::python {

namespace nb = nanobind;

namespace {
nb::object index_or_none(int index) {
  if (index < 0) return nb::none();
  return nb::int_(index);
}

nb::object text_or_none(const std::string& text) {
  if (text.empty()) return nb::none();
  return nb::str(text.c_str(), text.size());
}

// The library's option names as the package's keyword arguments: the options table's names.
std::string in_python_terms(const std::string& text) {
  return in_app_terms(text, [](const OptionSpec& o) { return o.name; });
}

void raise(const char* python_class, const Error& e) {
  nb::object cls = nb::module_::import_("smoothsketch._errors").attr(python_class);
  const std::string message = in_python_terms(e.what());
  nb::object exc = cls(nb::str(message.c_str(), message.size()), index_or_none(e.stroke()),
                       index_or_none(e.point()), text_or_none(in_python_terms(e.hint())));
  PyErr_SetObject(cls.ptr(), exc.ptr());
}
}  // namespace

void register_error_translator() {
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const NotCompletableError& e) {
      raise("NotCompletableError", e);
    } catch (const LimitError& e) {
      raise("LimitError", e);
    } catch (const IoError& e) {
      raise("FileError", e);
    } catch (const Error& e) {
      raise("InputError", e);
    }
  });
}

}  // namespace smoothsketch::python
