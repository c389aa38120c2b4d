#include "python/src/errors.hpp"

#include <cstdlib>
#include <exception>

#include "engine/kernel/error.hpp"

namespace arfds::py {

namespace {

pyb::object cls(const char* name) { return pyb::module_::import("arfds._errors").attr(name); }

// Messages may hold bytes that are not UTF-8 (a path's, os.fsdecode(b"g\xff.yaml")): pybind11's
// own conversion raised UnicodeDecodeError in place of the error. Text shows them as \xff;
// a file name keeps them as surrogates, so os.fsencode gives the path back.
pyb::str decoded(const std::string& s, const char* errors) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), errors);
  if (!o) throw pyb::error_already_set();
  return pyb::reinterpret_steal<pyb::str>(o);
}

pyb::dict problem(const LoadError& e) {
  pyb::dict d;
  d["file"] = decoded(e.where().file, "surrogateescape");
  d["line"] = e.where().line;
  d["column"] = e.where().column;
  d["block"] = text(e.block_path());
  d["message"] = text(e.bare_message());
  d["text"] = text(e.what());
  return d;
}

// "t = 12.3 s: signal 'x' is nan, produced by block 'a.b' (Gain)": the time, the signal and the
// producing block of Simulation::check_finite's message (None where the message has none).
void fault_fields(const std::string& m, pyb::object& t, pyb::object& sig, pyb::object& block) {
  t = sig = block = pyb::none();
  if (m.rfind("t = ", 0) == 0) {
    char* end = nullptr;
    const double v = std::strtod(m.c_str() + 4, &end);
    if (end != m.c_str() + 4) t = pyb::float_(v);
  }
  auto quoted = [&](const std::string& after) -> pyb::object {
    const auto a = m.find(after);
    if (a == std::string::npos) return pyb::none();
    const auto b = a + after.size();
    const auto c = m.find('\'', b);
    if (c == std::string::npos) return pyb::none();
    return text(m.substr(b, c - b));
  };
  sig = quoted("signal '");
  block = quoted("block '");
}

}  // namespace

pyb::str text(const std::string& s) { return decoded(s, "backslashreplace"); }

pyb::object diagram_error(const std::string& what) { return cls("DiagramError")(text(what)); }
pyb::object scenario_error(const std::string& what) { return cls("ScenarioError")(text(what)); }

pyb::object run_fault(const std::string& what, pyb::object result) {
  pyb::object t, sig, block;
  fault_fields(what, t, sig, block);
  return cls("RunFault")(text(what), t, sig, block, result);
}

void raise(const pyb::object& exc) {
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
  throw pyb::error_already_set();
}

void register_errors() {
  pyb::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const LoadErrors& e) {
      pyb::list all;
      for (const auto& x : e.all()) all.append(problem(x));
      pyb::object exc = cls("DiagramError")(text(e.what()), all);
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
    } catch (const LoadError& e) {
      pyb::list all;
      all.append(problem(e));
      pyb::object exc = cls("DiagramError")(text(e.what()), all);
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
    } catch (const NumericalFault& e) {
      pyb::object exc = run_fault(e.what(), pyb::none());
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
    } catch (const RunError& e) {
      pyb::object exc = scenario_error(e.what());
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
    }
  });
}

}  // namespace arfds::py
