# simulation/emulators/dynamixel: sources added to fidseek_emulators
