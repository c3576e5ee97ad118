# common: es
# Palabras compartidas por toda la aplicación: los nombres de los controladores y de los campos
# ajustables (la tabla del núcleo: `fuzzyarm parameters`). Los símbolos matemáticos no cambian.

## Controladores (leyendas, tablas, casillas)
controller-pd = PD + gravedad
controller-smc = modo deslizante
controller-l2 = L2 robusto, sin observador
controller-proposed = L2 + difuso adaptativo (por articulación)
controller-conventional = L2 + difuso convencional
controller-script = tu script

## Campos ajustables: el nombre de un deslizador y su texto emergente

field-control-c-name = c (pendiente de deslizamiento)
field-control-c-help = s = e' + c e (ec. 6; la ec. 6 impresa dice c e', una errata: con c e' la variable de deslizamiento no contendría el error de posición). La usan el SMC y las leyes L2.
field-control-observer-beta-name = beta (adaptación)
field-control-observer-beta-help = ec. 13: w' = -beta s phi (con el signo impreso; cancela el término cruzado de V)
field-control-l2-lambda-name = lambda (nivel L2)
field-control-l2-lambda-help = ec. 12: la ganancia sobre s es 1/(2 lambda^2) + 1/2. Las ecs. 15-16 impresas elevan beta al cuadrado donde lambda^2 completa el cuadrado; la cota mostrada bajo las métricas usa lambda^2.
field-control-smc-k-name = K (SMC)
field-control-smc-k-help = el artículo no da ganancia para el SMC; el valor de 50 N m es nuestro
field-control-smc-boundary-layer-name = capa límite del SMC
field-control-smc-boundary-layer-help = 0 = sgn(s) exacta; si no, sat(s / ancho)
field-control-pd-kp-name = Kp (PD)
field-control-pd-kp-help = la rigidez del PD, por articulación; el artículo no da ganancias PD: el valor de 100 N m/rad es nuestro
field-control-pd-kd-name = Kd (PD)
field-control-pd-kd-help = el amortiguamiento del PD, por articulación; el artículo no da ganancias PD: el valor de 20 N m s/rad es nuestro
field-control-observer-memberships-name = funciones de pertenencia por entrada
field-control-observer-memberships-help = las funciones de pertenencia por entrada del observador difuso: m^2 reglas por articulación en el observador propuesto, m^(2n) en el convencional; cambiarlo reinicia desde t = 0
field-control-observer-width-factor-name = ancho de pertenencia
field-control-observer-width-factor-help = el ancho de cada función de pertenencia gaussiana como múltiplo de la separación entre centros (1: ancho = separación)
field-plant-friction-coulomb-name = fricción de Coulomb
field-plant-friction-coulomb-help = d = F sgn(q') por articulación (sección 4.2 del artículo: 30 N m); se aplica en vivo
field-plant-mass-scale-name = escala de masa e inercia
field-plant-mass-scale-help = las masas e inercias reales de los eslabones respecto al modelo del controlador; reinicia
field-simulation-dt-name = dt
field-simulation-dt-help = el paso fijo de RK4; el periodo de control es un número entero de ellos; reinicia
field-simulation-control-period-name = periodo de control
field-simulation-control-period-help = cada cuánto se ejecuta el controlador muestreado, un número entero de dt (con retención de orden cero entre medias); reinicia
field-simulation-horizon-name = horizonte de las métricas
field-simulation-horizon-help = la duración de una ejecución y de la ventana de las métricas; reinicia

## Gráficas (la tabla del núcleo): el nombre corto de un menú y lo que muestra

plot-error-label = error de posición e
plot-error-title = error de posición e
plot-velocity-label = error de velocidad e'
plot-velocity-title = error de velocidad e'
plot-torque-label = par tau
plot-torque-title = par tau
plot-disturbance-label = perturbación
plot-disturbance-title = perturbación: estimación d_hat frente a la d real
plot-bound-label = cota L2
plot-bound-title = cota L2 de la ec. 12: J_s(t) = int |s|^2 dt, continua, <= B(t) = lambda^2 int |d|^2 dt + s(0)'M0 s(0), discontinua; escala logarítmica
plot-sliding-label = variable de deslizamiento s
plot-sliding-title = variable de deslizamiento s = e' + c e
plot-script-label = señales del script
plot-script-title = las señales de la ley del script (signals en lo que devuelve fn control)

## Métricas (la tabla del núcleo): la etiqueta de una fila, el título de una columna estrecha, lo que mide

metric-max-abs-e-label = máx |e|
metric-max-abs-e-column = máx |e|
metric-max-abs-e-about = el mayor error de posición en [0, horizonte]
metric-max-abs-de-after-settle-label = máx |e'| tras asentarse
metric-max-abs-de-after-settle-column = máx |e'| asentado
metric-max-abs-de-after-settle-about = el mayor error de velocidad tras el tiempo de asentamiento
metric-rms-e-label = RMS e
metric-rms-e-column = RMS e
metric-rms-e-about = la media cuadrática (RMS) del error de posición en [0, horizonte]
metric-max-abs-e-after-2s-label = máx |e| tras 2 s
metric-max-abs-e-after-2s-column = máx |e| > 2 s
metric-max-abs-e-after-2s-about = precisión en régimen permanente: el mayor error de posición tras 2 s
metric-peak-abs-tau-label = pico |tau|
metric-peak-abs-tau-column = pico |tau|
metric-peak-abs-tau-about = el mayor par aplicado en [0, horizonte]
metric-tau-pp-after-2s-label = tau p-p tras 2 s
metric-tau-pp-after-2s-column = tau p-p > 2 s
metric-tau-pp-after-2s-about = el rango pico a pico del par tras 2 s
metric-chattering-index-label = chattering
metric-chattering-index-column = chattering
metric-chattering-index-about = la variación total del par por segundo de tiempo simulado
metric-max-abs-tau-rate-label = máx |tau'|
metric-max-abs-tau-rate-column = máx |tau'|
metric-max-abs-tau-rate-about = el mayor cambio del par de un paso de integración al siguiente, por segundo
metric-rms-dhat-error-after-1s-label = RMS d_hat - d tras 1 s
metric-rms-dhat-error-after-1s-column = RMS d_hat - d
metric-rms-dhat-error-after-1s-about = cuánto dista la estimación del observador de la perturbación real, RMS tras 1 s
metric-l2-margin-label = margen L2 B / J_s
metric-l2-margin-column = cota L2 J_s <= B
metric-l2-margin-about = La ley L2 de la ec. 12 garantiza J_s(t) = int_0^t |s|^2 dt <= B(t) = lambda^2 int_0^t |eps|^2 dt + 2 V(0), con V = 1/2 s'M0 s + |W - W*|^2 / (2 beta). Los pesos ideales W* son desconocidos: W* = 0 siempre es admisible, así que eps = d (la perturbación total verdadera frente al modelo nominal) y, con W(0) = 0, 2 V(0) = s(0)' M0(q(0)) s(0). B/J_s indica cuán conservadora es la cota. La demostración cubre la ley en tiempo continuo; el control muestreado puede romperla con un periodo de control grande, y entonces aquí se lee NO se cumple. (Las ecs. 15-16 impresas escriben beta^2 donde lambda^2 completa el cuadrado.)

## Tunable fields: a picker's or an axis's short label, with the unit

field-control-c-label = c, 1/s
field-control-observer-beta-label = beta
field-control-l2-lambda-label = lambda
field-control-smc-k-label = K (SMC), N m
field-control-smc-boundary-layer-label = capa límite, rad/s
field-control-pd-kp-label = Kp, N m/rad
field-control-pd-kd-label = Kd, N m s/rad
field-control-observer-memberships-label = funciones de pertenencia m
field-control-observer-width-factor-label = ancho de pertenencia
field-plant-friction-coulomb-label = fricción de Coulomb, N m
field-plant-mass-scale-label = discrepancia de masa (escala)
field-simulation-dt-label = dt, s
field-simulation-control-period-label = periodo de control, s
field-simulation-horizon-label = horizonte de las métricas, s

## The law editor's templates

template-pd-label = PD + gravedad
template-computed-torque-label = par calculado con PID
template-sliding-mode-label = modo deslizante
template-l2-label = la ley L2 del artículo

## The views a lesson points at (a plot is named by its label)

view-arm = vista del brazo
view-metrics = tabla de métricas
view-observer = dentro del observador
view-lesson = panel de la lección

## Las descripciones de los preajustes incluidos (se muestran bajo el preajuste mientras la configuración coincide con él)

preset-panda-description = Franka Emika Panda (URDF de example-robot-data), dedos bloqueados: las siete articulaciones del brazo siguen cosenos en torno a la postura de preparación (ready), fricción de Coulomb de 4.35 N m en las articulaciones grandes y de 0.6 N m en la muñeca, control a 1 kHz. Ganancias deducidas a partir del brazo (README, "Your own robot"); las 5^14 reglas del observador convencional superan el límite.
preset-paper-friction-description = Sección 4.2 del artículo: como paper-nominal, con fricción de Coulomb d = 30 sgn(q') en ambas articulaciones.
preset-paper-mismatch-description = La fricción de la sección 4.2 más una planta un 20% más pesada que el modelo nominal del controlador (todas las masas e inercias de los eslabones x 1.2). El artículo no da cifras para este caso.
preset-paper-nominal-description = Sección 4.1 del artículo: brazo de dos eslabones (dos barras uniformes, |g| = 1), q1d = q2d = sin t partiendo del reposo, sin perturbación, con las ganancias del artículo c = 20, beta = 800, lambda = 0.03.
preset-three-link-description = Tres barras uniformes (2, 1.5, 1 kg; 1, 0.8, 0.6 m) bajo la gravedad completa de 9.81 m/s^2, senos desfasados, fricción de Coulomb de 10 N m. No procede del artículo: muestra el método con más de dos eslabones.
preset-ur5-circle-description = Universal Robots UR5: el origen de tool0 recorre un círculo de 0.1 m de radio, una vuelta en 4 s, en el plano vertical x = 0.5 m delante del robot, centrado en (0.5, 0.11, 0.43) m, empezando por su punto más alto y girando alrededor de +x según la regla de la mano derecha; la orientación de la herramienta se mantiene como en la postura de preparación (ready). La referencia de las articulaciones procede de una cinemática inversa por mínimos cuadrados amortiguados; planta y ganancias como en el preajuste ur5.
preset-ur5-description = Universal Robots UR5 (URDF de example-robot-data): cada articulación sigue un coseno de 0.5 rad en torno a la postura de preparación (ready) con el codo arriba, fricción de Coulomb de 7.5 N m en las articulaciones grandes y de 1.4 N m en la muñeca, control a 1 kHz. Ganancias deducidas a partir del brazo (README, "Your own robot"); las 5^12 reglas del observador convencional superan el límite.
