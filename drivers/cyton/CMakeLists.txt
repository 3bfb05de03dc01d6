# Sources of drivers/cyton are added to fidseek_drivers here (target_sources(fidseek_drivers PRIVATE ...)).
