#include "py_common.hpp"

#include <pythread.h>

#include <cmath>

namespace eikon::python {

namespace {

// The main thread's identity, read once when the module is imported: only
// there does Python run signal handlers (PyErr_CheckSignals elsewhere is a no-op).
unsigned long mainThreadIdent() {
  static const unsigned long ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  return ident;
}

// Time between two checks of Python's signal handlers.
constexpr auto interruptPeriod = std::chrono::milliseconds(100);

PyObject* newException(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string qualified = std::string("eikon.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

}  // namespace

void registerErrors(py::module_& m) {
  // Module-lifetime references: the translator below raises them.
  static PyObject* error = newException(m, "Error", PyExc_RuntimeError, "Base of every error eikon raises.");
  static PyObject* invalid = newException(m, "InvalidArgument", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr(),
                                          "Bad input: a value out of range, a malformed file, an unknown name. "
                                          "The message names the offending value.");
  static PyObject* resource = newException(m, "ResourceError", py::make_tuple(py::handle(error), py::handle(PyExc_MemoryError)).release().ptr(),
                                           "A request the machine cannot satisfy, such as a grid larger than memory.");
  static PyObject* io = newException(m, "IoError", py::make_tuple(py::handle(error), py::handle(PyExc_OSError)).release().ptr(),
                                     "Reading or writing a file failed.");
  mainThreadIdent();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const ResourceError& e) {
      PyErr_SetString(resource, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(io, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

InterruptObserver::InterruptObserver()
    : mainThread_(PyThread_get_thread_ident() == mainThreadIdent()),
      next_(std::chrono::steady_clock::now() + interruptPeriod) {}

InterruptObserver::~InterruptObserver() {
  if (type_ != nullptr || value_ != nullptr || trace_ != nullptr) {
    py::gil_scoped_acquire gil;
    Py_XDECREF(type_);
    Py_XDECREF(value_);
    Py_XDECREF(trace_);
  }
}

bool InterruptObserver::cancelled() {
  if (type_ != nullptr) return true;  // a handler raised: keep stopping
  // A parallel solver may poll from a worker thread; only the main thread can see a signal.
  if (!mainThread_ || PyThread_get_thread_ident() != mainThreadIdent()) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + interruptPeriod;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  PyErr_Fetch(&type_, &value_, &trace_);
  return true;
}

void InterruptObserver::raiseIfInterrupted() {
  if (type_ == nullptr) return;
  PyErr_Restore(type_, value_, trace_);
  type_ = value_ = trace_ = nullptr;
  throw py::error_already_set();
}

py::object toPython(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = toPython(v);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(toPython(v));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

std::string reprText(py::handle v) { return std::string(py::str(py::repr(v))); }

double toDouble(py::handle v, const std::string& what) {
  if (py::isinstance<py::bool_>(v) || !(PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()) || PyNumber_Check(v.ptr()))) {
    throw InvalidArgument(what + " must be a number, got " + reprText(v));
  }
  try {
    return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
  } catch (const py::error_already_set&) {
    throw InvalidArgument(what + " must be a number, got " + reprText(v));
  }
}

bool toFlag(py::handle v, const std::string& what) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance(v, py::module_::import("numpy").attr("bool_"))) return py::bool_(py::reinterpret_borrow<py::object>(v));
  if (PyLong_Check(v.ptr())) {
    const long long i = py::reinterpret_borrow<py::int_>(v).cast<long long>();
    if (i == 0 || i == 1) return i == 1;
  }
  throw InvalidArgument(what + " must be True or False (or a sequence of them, one per axis), got " + reprText(v));
}

py::array numericArray(py::handle v, const std::string& what) {
  if (py::isinstance<py::module_>(v) || v.is_none()) {
    throw InvalidArgument(what + " must be a NumPy array, got " + reprText(v));
  }
  const py::module_ np = py::module_::import("numpy");
  if (np.attr("ma").attr("isMaskedArray")(v).cast<bool>()) {
    throw InvalidArgument(what + " is a masked array; fill it first (masked cells as obstacles: " + what +
                          ".filled(0)), or use eikon.skfmm, which reads masks as scikit-fmm does");
  }
  py::array a;
  try {
    a = np.attr("asanyarray")(v);
  } catch (const py::error_already_set& e) {
    throw InvalidArgument(what + " is not array-like: " + std::string(e.what()));
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    throw InvalidArgument(what + " has dtype " + std::string(py::str(a.dtype())) +
                          "; give real numbers (float64 and float32 are read without a copy, the others converted)");
  }
  if (a.ndim() < 2 || a.ndim() > 4) {
    throw InvalidArgument(what + " has " + std::to_string(a.ndim()) + " dimensions; eikon works in 2 to 4");
  }
  return a;
}

template <class ValueT>
FieldArray<ValueT>::FieldArray(py::handle v, const std::string& what) : source_(numericArray(v, what)) {
  const int flags = source_.flags();
  needsCopy_ = !(source_.dtype().is(py::dtype::of<ValueT>()) && (flags & py::array::c_style) != 0 &&
                 (flags & py::detail::npy_api::NPY_ARRAY_ALIGNED_) != 0 &&
                 py::type::handle_of(source_).is(py::module_::import("numpy").attr("ndarray")));
  array_ = source_;  // replaced by the copy when one is needed
}

template <class ValueT>
void FieldArray<ValueT>::materialise() {
  if (!needsCopy_ || copied_) return;
  copied_ = true;
  // One converting copy: another dtype, Fortran order, strided views, unaligned data, subclasses.
  array_ = py::module_::import("numpy").attr("array")(source_, py::arg("dtype") = py::dtype::of<ValueT>(),
                                                      py::arg("order") = "C", py::arg("copy") = true,
                                                      py::arg("subok") = false);
}

template class FieldArray<double>;
template class FieldArray<float>;

std::int64_t toInteger(py::handle v, const std::string& what) {
  const bool boolean = py::isinstance<py::bool_>(v) || py::isinstance(v, py::module_::import("numpy").attr("bool_"));
  if (boolean || !PyIndex_Check(v.ptr())) throw InvalidArgument(what + " must be an integer, got " + reprText(v));
  const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow != 0) throw InvalidArgument(what + " is " + reprText(i) + ", beyond the 64-bit range");
  return x;
}

solvers::ParamSet toSolverParams(py::handle v) {
  solvers::ParamSet params;
  if (v.is_none()) return params;
  if (!py::isinstance<py::dict>(v)) {
    throw InvalidArgument("params must be a dict of parameter names to values, got " + reprText(v));
  }
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value) || !(PyNumber_Check(value.ptr()) || py::isinstance<py::str>(value))) {
      throw InvalidArgument("parameter " + name + " must be a number, got " + reprText(value));
    }
    // repr of a float is its shortest exact form; the registry parses and range-checks it.
    params.set(name, py::isinstance<py::str>(value) ? std::string(py::str(value)) : reprText(value));
  }
  return params;
}

int toThreads(py::handle v) {
  if (v.is_none()) return 0;
  return solvers::checkThreads(toInteger(v, "threads"), "threads");
}

}  // namespace eikon::python
