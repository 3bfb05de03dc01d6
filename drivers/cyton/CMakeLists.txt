# drivers/cyton: fidseek_cyton_codec (pure) and fidseek_cyton (client); add the client to fidseek_drivers.
