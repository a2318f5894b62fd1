#pragma once
// Boost.Odeint without its false alarms: GCC 12 warns that the Fehlberg stepper's scratch arrays are copied
// uninitialized when the controlled stepper is built; they are overwritten before any use, so the warnings
// are silenced for the header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop
