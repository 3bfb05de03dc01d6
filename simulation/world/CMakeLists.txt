# simulation/world
