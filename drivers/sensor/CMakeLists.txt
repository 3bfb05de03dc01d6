# drivers/sensor: fidseek_sensor_codec (pure) and fidseek_sensor (client); add the client to fidseek_drivers.
