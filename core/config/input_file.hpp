#pragma once
/// \file
/// Reading a whole input file with a bound: every file a program reads (configuration, scenario,
/// receiver flow table) goes through ReadInputFile, which accepts only a regular file (a FIFO, a
/// device such as /dev/zero, a socket or a directory is refused before it is opened for reading)
/// no larger than the limit of its kind, and never reads more than that limit. Not real-time
/// safe (allocates and throws).

#include <cstddef>
#include <string>

namespace aar {

/// Largest configuration or scenario file: 1 MiB; it also bounds YAML parsing time, which grows
/// faster than linearly with one long scalar [bytes].
inline constexpr std::size_t kMaxYamlFileBytes = std::size_t{1} << 20;
/// Largest receiver flow-table file: 256 MiB [bytes].
inline constexpr std::size_t kMaxFlowTableFileBytes = std::size_t{256} << 20;

/// The contents of the regular file `path`, at most `max_bytes` long [bytes]. `what` names the
/// kind in messages ("configuration file"). Throws InputError "path: problem" when the file
/// is missing, not a regular file, larger than `max_bytes` (also when it grows while being read)
/// or unreadable.
std::string ReadInputFile(const std::string& path, const char* what, std::size_t max_bytes);

}  // namespace aar
