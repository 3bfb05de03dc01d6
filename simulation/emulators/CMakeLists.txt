# simulation/emulators
