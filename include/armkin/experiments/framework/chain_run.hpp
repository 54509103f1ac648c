// What every chain experiment's Config shares (the model, the chain and, where it has one, the
// seed), copied into another experiment's Config: a mode's config from the command's (ik), a
// step's from the ladder's. The rest the caller sets, member by member, as it means.
#pragma once

namespace armkin::experiments {

template <class To, class From>
To chain_run_of(const From& c) {
  To t{};
  t.model = c.model;
  t.chain = c.chain;
  if constexpr (requires { t.seed = c.seed; }) t.seed = c.seed;
  return t;
}

}  // namespace armkin::experiments
