# controls: es
controls-language = Idioma
controls-language-hover = el idioma de los textos de la aplicación; un enlace con #lang=en, #lang=es o #lang=zh-CN se abre en él

## Secciones del panel izquierdo

controls-section-controllers = Controladores
controls-section-gains = Ganancias
controls-section-observer = Observador
controls-section-plant = Planta
controls-section-simulation = Simulación
controls-section-designs = Diseños (fijar y comparar)
controls-section-configuration = Configuración (JSON, CSV)
controls-section-display = Visualización
controls-section-faithfulness = Dónde se aparta del artículo impreso

## Visualización

controls-ui-scale = Escala de la interfaz
controls-ui-scale-hover = el tamaño de todo lo dibujado (en la aplicación nativa, también Ctrl + y Ctrl -)
controls-high-contrast = alto contraste
controls-high-contrast-hover = blanco sobre negro, un marco alrededor de cada control, amarillo en el que tiene el foco
controls-sound = escuchar el error de seguimiento
controls-sound-hover = una nota cuyo tono sigue el mayor error articular de una ejecución: de { $low_pitch } Hz con { $low_error } rad o menos a { $high_pitch } Hz con { $high_error } rad o más, en escala logarítmica
controls-sound-refused = sin sonido: { $reason }
controls-heard-run = ejecución escuchada
controls-heard-none = ninguna
controls-volume = volumen

## Deslizadores de la tabla de campos ajustables

controls-no-row = { $path }: sin fila en la tabla
controls-joints-differ = { $name }, articulación 1 (las articulaciones difieren; escala todas)

## Dónde se aparta el simulador del artículo impreso

controls-faithfulness-sliding = La ec. 6 impresa dice s = e' + c e'. Así, s no contendría el error de posición; la ley se construye sobre s = e' + c e, y este simulador también.
controls-faithfulness-square = Las ecs. 15-16 escriben beta^2 donde lambda^2 completa el cuadrado: la ganancia sobre s es 1/(2 lambda^2) + 1/2, y la cota L2 bajo las métricas usa lambda^2.
controls-faithfulness-inertia = La matriz de inercia nominal M0 impresa no es definida positiva (en q2 = pi su determinante es negativo), así que ningún brazo la tiene. Este brazo es el coherente con las constantes impresas: dos barras uniformes de 2/3 y 4/3 kg y 1.5 m, con la gravedad escalada a 1.
controls-faithfulness-coriolis = La matriz de Coriolis impresa no corresponde a la M impresa. Aquí C se obtiene de los símbolos de Christoffel de M, de modo que M' - 2C es antisimétrica, como exige la demostración de estabilidad.
controls-faithfulness-gains = El artículo no da ganancias para el PD ni para el modo deslizante: Kp = 100, Kd = 20 y K = 50 N m son nuestras, y toda comparación con ellas lo indica.
controls-faithfulness-urdf = En un robot de un URDF (ur5, panda) la muñeca es cien veces más ligera que el hombro, y el -k s del artículo quedaría frenado por ella. Ahí el término sobre s se pondera por la inercia, -k M0 s / lambda_min(M0): cada articulación converge tan rápido como la más ligera, y la cota L2 se cumple con la misma lambda (mientras el brazo no sea más ligero que el lambda_min(M0) hallado en una rejilla de sus configuraciones). Los preajustes del artículo conservan -k s.

## Preajuste y controladores

controls-preset = Preajuste
controls-preset-custom = (personalizado)
controls-controllers-restart = (cambiar el conjunto reinicia desde t = 0)

## Ganancias

controls-sliding-gain = ganancia sobre s: { $gain }
controls-inertia-weighting = ponderar el término sobre s por la inercia
controls-inertia-weighting-hover = -k M0(q) s / lambda_min(M0) en lugar del -k s del artículo: cada articulación converge al ritmo de la más ligera, y la cota L2 se cumple con la misma lambda mientras el brazo no sea más ligero que el lambda_min(M0) hallado en una rejilla. Para brazos cuyas inercias articulares difieren en un factor de cien (los preajustes URDF lo usan).

## Observador

controls-rules = reglas: { $proposed } por articulación (propuesto), { $conventional } (convencional, m^{ $exponent })
controls-rules-too-many = demasiadas
controls-rules-over = por encima del límite de { $limit }: el controlador convencional no puede ejecutarse
controls-observer-inputs = entradas
controls-observer-inputs-paper = (e, s) artículo
controls-modification = modificación robusta
controls-modification-hover = más allá del artículo: acota los pesos del observador, que la ec. 13 deja derivar (Ioannou y Sun)
controls-modification-none = ninguna (la del artículo)
controls-modification-sigma = sigma
controls-modification-e = modificación e
controls-modification-projection = proyección
controls-modification-dead-zone = zona muerta
controls-modification-radius = radio de los pesos de cada articulación
controls-modification-width = sin adaptación mientras |s| <=

## Simulación

controls-control-steps = = { $steps ->
    [one] { $steps } paso
   *[other] { $steps } pasos
  } de dt
controls-evaluation = controlador evaluado
controls-evaluation-sampled = muestreado (ZOH)
controls-evaluation-continuous = en cada etapa de RK4
controls-simulation-restart = (cambiarlos reinicia desde t = 0)

## Diseños (fijar y comparar)

controls-pin = Fijar
controls-pin-hover = guardar la configuración actual como un diseño: sus ejecuciones se simulan junto a las ejecuciones en vivo y se dibujan como fantasmas, y las métricas se comparan con él
controls-no-design = ningún diseño fijado
controls-copy-link = Copiar enlace con diseños
controls-copy-link-hover = un enlace a esta página con la configuración y todos los diseños fijados (la barra de direcciones solo guarda la configuración)
controls-design-show = mostrar
controls-design-show-hover = dibujar sus trazas y brazos como fantasmas
controls-design-name-hover = el nombre del diseño, en la leyenda y en las métricas
controls-design-compare = comparar
controls-design-compare-hover = la tabla de métricas muestra este diseño junto a las ejecuciones en vivo
controls-design-export-hover = exportar su configuración
controls-design-remove = quitar
controls-design-name = diseño { $number }
controls-design-unnamed = (sin nombre)
controls-designs-left-out = diseños fijados omitidos, su configuración ya no es válida: { $designs }

## Configuración: entrada y salida (JSON, CSV)

controls-export-json = Exportar JSON
controls-export-json-hover = la configuración actual, en el esquema de assets/config.schema.json
controls-import = Importar JSON o URDF…
controls-import-hover = una configuración (.json) o un robot (.urdf): una nueva configuración para ese brazo, con valores por defecto deducidos de él. O suelta cualquiera de los dos archivos en la ventana
controls-export-csv = Exportar CSV
controls-export-csv-hover = las señales registradas de cada ejecución
controls-copy-json = Copiar JSON
controls-show-current = Mostrar la actual
controls-apply-text = Aplicar texto
controls-apply-text-hover = importar el JSON del cuadro de abajo
controls-paste-hint = pegar aquí una configuración y luego Aplicar texto
controls-rejected = { $origin } fue rechazado; no cambió nada:
controls-own-friction = más la fricción propia de cada articulación (ajustada a un registro): Coulomb { $coulomb } N m; carga útil { $payload } kg
