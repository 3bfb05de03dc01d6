# drivers/pioneer: fidseek_pioneer_codec (pure) and fidseek_pioneer (client); add the client to fidseek_drivers.
