"""Many runs: parameter sweeps (:mod:`.sweep`) and the batch runner of ``srbdesign run``
(:mod:`.config` validates a config, :mod:`.records` resolves its records, :mod:`.runner` runs
its jobs in parallel and writes the results folder). Above the design layer, below the CLI."""
