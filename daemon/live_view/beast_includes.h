#pragma once

// Every Boost.Beast header the live view uses, in one place, with the Asio ones (see
// daemon/server/asio_includes.h for why -Wnull-dereference is silenced inside them, and only there).
#include "daemon/server/asio_includes.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#pragma GCC diagnostic pop
