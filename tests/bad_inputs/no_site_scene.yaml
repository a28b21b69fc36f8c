# Bad input: a scene without the site named 'optical_center'.
scene: no_site.xml
