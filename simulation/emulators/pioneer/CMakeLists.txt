# simulation/emulators/pioneer: sources added to fidseek_emulators
