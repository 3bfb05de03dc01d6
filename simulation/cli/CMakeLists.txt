# simulation/cli
