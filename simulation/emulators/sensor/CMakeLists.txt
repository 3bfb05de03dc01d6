# simulation/emulators/sensor: sources added to fidseek_emulators
